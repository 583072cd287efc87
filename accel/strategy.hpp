// The strategy interface of DESIGN.md: built from a PrimitiveSet and a parameter object, it
// answers `intersect` (closest hit on [tmin, tmax], ties to the lower id) and `occluded` (any
// hit), per ray for the renderer and in batches for the harness, each in a timing variant that
// counts nothing and a counting variant that counts every test exactly.
#pragma once

#include <algorithm>
#include <cstdint>
#include <span>
#include <vector>

#include <nlohmann/json.hpp>

#include "accel/common/cone_walk.hpp"
#include "core/error.hpp"
#include "core/prepared_ray.hpp"
#include "core/ray.hpp"
#include "core/stats.hpp"
#include "scene/primitive_set.hpp"

namespace cb {

struct CameraFrame;

class Strategy {
 public:
  virtual ~Strategy() = default;

  virtual bool intersect(const Ray& ray, Hit& hit) const = 0;
  virtual bool intersect(const Ray& ray, Hit& hit, Counters& counters) const = 0;
  virtual bool occluded(const Ray& ray) const = 0;
  virtual bool occluded(const Ray& ray, Counters& counters) const = 0;

  // Batches; `hits` / `blocked` must be as long as `rays`.
  virtual void intersect(std::span<const Ray> rays, std::span<Hit> hits) const = 0;
  virtual void intersect(std::span<const Ray> rays, std::span<Hit> hits,
                         Counters& counters) const = 0;
  virtual void occluded(std::span<const Ray> rays, std::span<uint8_t> blocked) const = 0;
  virtual void occluded(std::span<const Ray> rays, std::span<uint8_t> blocked,
                        Counters& counters) const = 0;

  // Cone queries (scene/cone_query.hpp): `out` becomes every primitive the cone meets on its
  // range with its coverage and depth, nearest first; the counting variant counts the walk's
  // tests. A strategy without a cone walk throws UsageError naming itself.
  virtual void cone(const ConeQuery& query, std::vector<ConeFragment>& out) const;
  virtual void cone(const ConeQuery& query, std::vector<ConeFragment>& out,
                    Counters& counters) const;

  // Name, parameters and figures: nodes, bytes, depth, build_ms, and strategy-specific ones.
  virtual nlohmann::json info() const = 0;

  // Eye rays. Before tracing a camera's sample grid the renderer announces it with
  // prepare_eye_rays; each eye ray is then asked by its sample index, sample = y * frame.nx + x
  // for the ray frame.eye_ray(x, y). A strategy exploiting that coherence (the z-buffer) builds
  // per-camera data in prepare; it is const because renderers hold strategies const, so that
  // data is a cache, and prepare must not run concurrently with queries. The defaults ignore
  // the grid: every other strategy answers eye rays like any other ray.
  virtual void prepare_eye_rays(const CameraFrame& /*frame*/) const {}
  virtual bool intersect_eye(uint32_t /*sample*/, const Ray& ray, Hit& hit) const {
    return intersect(ray, hit);
  }
  virtual bool intersect_eye(uint32_t /*sample*/, const Ray& ray, Hit& hit,
                             Counters& counters) const {
    return intersect(ray, hit, counters);
  }
};

// Rejects a ray the kernels cannot answer meaningfully (NaN/inf origin or direction, zero
// direction, NaN interval, tmin < 0): the API's guarantee that no NaN enters a traversal.
inline void check_ray(const Ray& r) {
  if (!is_valid(r))
    throw UsageError("invalid ray: non-finite or zero direction, NaN interval or tmin < 0");
}

// Implements the interface once for every strategy: `Impl` provides
//   template <class Stats> bool closest(const PreparedRay&, Hit&, Stats&) const;
//   template <class Stats> bool any(const PreparedRay&, Stats&) const;
// and both variants are instantiated from the same traversal code (DESIGN.md rule 1). An Impl
// that needs no PreparedRay (no reciprocals, no shear: Embree) takes `const Ray&` instead.
// An Impl may also answer the batches in packets of consecutive rays (the wide BVH's packet
// traversal): it then provides
//   uint32_t packet_size() const;  // rays per packet, 1..32; 1: the batches ray by ray
//   template <class Stats>         // returns the mask of rays that found a hit
//   uint32_t closest_packet(std::span<const Ray>, Hit*, uint32_t active, Stats&) const;
//   template <class Stats>         // returns the mask of occluded rays
//   uint32_t any_packet(std::span<const Ray>, uint32_t active, Stats&) const;
// where the packet's rays are valid, bit i of `active` is set for ray i unless tmin > tmax, and
// the closest hits start as for a single ray (start_closest); the checks, the empty-interval
// rule and the reset of a missed hit stay here, shared with the single-ray queries.
// An Impl answers cone queries when it provides (public)
//   const PrimitiveSet& primitives() const;
//   template <class Stats>  // appends the ids of every leaf or cell the cone may meet
//   void cone_candidates(const PreparedCone&, std::vector<uint32_t>& ids, Stats&) const;
// called only for a cone whose range reaches the scene (accel/common/cone_walk.hpp).
template <class Impl>
class StrategyBase : public Strategy {
 public:
  bool intersect(const Ray& ray, Hit& hit) const final {
    NoStats s;
    return run_closest(ray, hit, s);
  }
  bool intersect(const Ray& ray, Hit& hit, Counters& counters) const final {
    CountStats s{&counters};
    return run_closest(ray, hit, s);
  }
  bool occluded(const Ray& ray) const final {
    NoStats s;
    return run_any(ray, s);
  }
  bool occluded(const Ray& ray, Counters& counters) const final {
    CountStats s{&counters};
    return run_any(ray, s);
  }
  void intersect(std::span<const Ray> rays, std::span<Hit> hits) const final {
    NoStats s;
    closest_batch(rays, hits, s);
  }
  void intersect(std::span<const Ray> rays, std::span<Hit> hits, Counters& c) const final {
    CountStats s{&c};
    closest_batch(rays, hits, s);
  }
  void occluded(std::span<const Ray> rays, std::span<uint8_t> blocked) const final {
    NoStats s;
    any_batch(rays, blocked, s);
  }
  void occluded(std::span<const Ray> rays, std::span<uint8_t> blocked, Counters& c) const final {
    CountStats s{&c};
    any_batch(rays, blocked, s);
  }
  void cone(const ConeQuery& query, std::vector<ConeFragment>& out) const final {
    NoStats s;
    run_cone(query, out, s, nullptr);
  }
  void cone(const ConeQuery& query, std::vector<ConeFragment>& out, Counters& c) const final {
    CountStats s{&c};
    run_cone(query, out, s, &c);
  }

 private:
  const Impl& impl() const { return static_cast<const Impl&>(*this); }

  // What a query does around the traversal of a checked ray (check_ray; for_packets checks
  // the packets' rays), for single rays and packets alike: the hit starts empty at t = tmax,
  // an empty interval (tmin > tmax; tmax = NaN is ruled out by the check) hits nothing, and a
  // miss leaves Hit{}.
  static bool start_closest(const Ray& ray, Hit& hit) {
    hit = Hit{};
    hit.t = ray.tmax;
    return ray.tmin <= ray.tmax;
  }
  static bool finish_closest(Hit& hit, bool found) {
    if (!found) hit = Hit{};
    return found;
  }
  static bool start_any(const Ray& ray) { return ray.tmin <= ray.tmax; }

  // An Impl whose queries take the Ray as it is (Embree, which prepares rays itself) is given
  // it; the others get the PreparedRay.
  template <class Stats>
  static constexpr bool kTakesRays = requires(const Impl& i, const Ray& r, Hit& h, Stats& s) {
    i.closest(r, h, s);
  };

  template <class Stats>
  bool run_closest(const Ray& ray, Hit& hit, Stats& s) const {
    check_ray(ray);
    if (!start_closest(ray, hit)) return finish_closest(hit, false);
    if constexpr (kTakesRays<Stats>) return finish_closest(hit, impl().closest(ray, hit, s));
    else return finish_closest(hit, impl().closest(PreparedRay(ray), hit, s));
  }
  template <class Stats>
  bool run_any(const Ray& ray, Stats& s) const {
    check_ray(ray);
    if (!start_any(ray)) return false;
    if constexpr (kTakesRays<Stats>) return impl().any(ray, s);
    else return impl().any(PreparedRay(ray), s);
  }

  template <class Stats>
  void run_cone(const ConeQuery& query, std::vector<ConeFragment>& out, Stats& s,
                Counters* counters) const {
    if constexpr (requires(const Impl& i, const PreparedCone& c, std::vector<uint32_t>& ids) {
                    i.cone_candidates(c, ids, s);
                  }) {
      const PrimitiveSet& prims = impl().primitives();
      const PreparedCone cone(query, prims.scene_bounds());
      std::vector<uint32_t> candidates;
      if (!cone.empty() && prims.size() > 0) impl().cone_candidates(cone, candidates, s);
      finish_cone(prims, cone, candidates, out, counters);
    } else if (counters) {
      Strategy::cone(query, out, *counters);
    } else {
      Strategy::cone(query, out);
    }
  }

  // Cuts a batch into packets of k consecutive rays, the last one partial. An invalid ray ends
  // its packet early: the rays before it are answered, then check_ray throws for it, as the
  // single-ray loop would.
  template <class F>
  static void for_packets(std::span<const Ray> rays, uint32_t k, F&& packet) {
    for (std::size_t first = 0; first < rays.size();) {
      const std::size_t want = std::min<std::size_t>(k, rays.size() - first);
      std::size_t m = 0;
      while (m < want && is_valid(rays[first + m])) ++m;
      if (m > 0) packet(first, m);
      if (m < want) check_ray(rays[first + m]);  // throws
      first += m;
    }
  }

  template <class Stats>
  void closest_batch(std::span<const Ray> rays, std::span<Hit> hits, Stats& s) const {
    if constexpr (requires(const Impl& i) { i.packet_size(); }) {
      if (const uint32_t k = impl().packet_size(); k > 1) {
        for_packets(rays, k, [&](std::size_t first, std::size_t m) {
          uint32_t active = 0;
          for (std::size_t i = 0; i < m; ++i)
            active |= uint32_t(start_closest(rays[first + i], hits[first + i])) << i;
          const uint32_t found =
              impl().closest_packet(rays.subspan(first, m), hits.data() + first, active, s);
          for (std::size_t i = 0; i < m; ++i) finish_closest(hits[first + i], (found & active) >> i & 1);
        });
        return;
      }
    }
    for (std::size_t i = 0; i < rays.size(); ++i) run_closest(rays[i], hits[i], s);
  }
  template <class Stats>
  void any_batch(std::span<const Ray> rays, std::span<uint8_t> blocked, Stats& s) const {
    if constexpr (requires(const Impl& i) { i.packet_size(); }) {
      if (const uint32_t k = impl().packet_size(); k > 1) {
        for_packets(rays, k, [&](std::size_t first, std::size_t m) {
          uint32_t active = 0;
          for (std::size_t i = 0; i < m; ++i) active |= uint32_t(start_any(rays[first + i])) << i;
          const uint32_t occluded = impl().any_packet(rays.subspan(first, m), active, s);
          for (std::size_t i = 0; i < m; ++i) blocked[first + i] = (occluded & active) >> i & 1;
        });
        return;
      }
    }
    for (std::size_t i = 0; i < rays.size(); ++i) blocked[i] = run_any(rays[i], s);
  }
};

}  // namespace cb
