// The strategy interface of DESIGN.md: built from a PrimitiveSet and a parameter object, it
// answers `intersect` (closest hit on [tmin, tmax], ties to the lower id) and `occluded` (any
// hit), per ray for the renderer and in batches for the harness, each in a timing variant that
// counts nothing and a counting variant that counts every test exactly.
#pragma once

#include <cstdint>
#include <span>

#include <nlohmann/json.hpp>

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

  // Name, parameters and figures: nodes, bytes, depth, build_ms, and strategy-specific ones.
  virtual nlohmann::json info() const = 0;

  // Eye rays (issue 5). Before tracing a camera's sample grid the renderer announces it with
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
// and both variants are instantiated from the same traversal code (DESIGN.md rule 1).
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
    for (std::size_t i = 0; i < rays.size(); ++i) run_closest(rays[i], hits[i], s);
  }
  void intersect(std::span<const Ray> rays, std::span<Hit> hits, Counters& c) const final {
    CountStats s{&c};
    for (std::size_t i = 0; i < rays.size(); ++i) run_closest(rays[i], hits[i], s);
  }
  void occluded(std::span<const Ray> rays, std::span<uint8_t> blocked) const final {
    NoStats s;
    for (std::size_t i = 0; i < rays.size(); ++i) blocked[i] = run_any(rays[i], s);
  }
  void occluded(std::span<const Ray> rays, std::span<uint8_t> blocked, Counters& c) const final {
    CountStats s{&c};
    for (std::size_t i = 0; i < rays.size(); ++i) blocked[i] = run_any(rays[i], s);
  }

 private:
  const Impl& impl() const { return static_cast<const Impl&>(*this); }
  template <class Stats>
  bool run_closest(const Ray& ray, Hit& hit, Stats& s) const {
    check_ray(ray);
    hit = Hit{};
    hit.t = ray.tmax;
    const PreparedRay r(ray);
    if (!(ray.tmin <= ray.tmax) || !impl().closest(r, hit, s)) {
      hit = Hit{};
      return false;
    }
    return true;
  }
  template <class Stats>
  bool run_any(const Ray& ray, Stats& s) const {
    check_ray(ray);
    if (!(ray.tmin <= ray.tmax)) return false;
    const PreparedRay r(ray);
    return impl().any(r, s);
  }
};

}  // namespace cb
