// Shared pieces of the hard-case tests: a small deterministic generator, the loop that runs a
// case for every strategy variant (recording the tally for the report and requiring zero
// failures from every exact strategy), and the error measure used against the reference.
#pragma once

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "reference_intersector.hpp"
#include "stability_log.hpp"
#include "strategy_variants.hpp"

namespace cb::test {

// splitmix64: the same numbers on every platform (std distributions are not specified).
class Rng {
 public:
  explicit Rng(uint64_t seed) : s_(seed * 0x9e3779b97f4a7c15ull + 1) {}
  uint64_t next() {
    uint64_t z = (s_ += 0x9e3779b97f4a7c15ull);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
    return z ^ (z >> 31);
  }
  double uniform() { return double(next() >> 11) * 0x1.0p-53; }  // [0, 1)
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }
  DVec3 unit_vector() {
    const double z = uniform(-1.0, 1.0), phi = uniform(0.0, 2.0 * M_PI);
    const double r = std::sqrt(std::max(0.0, 1.0 - z * z));
    return {r * std::cos(phi), r * std::sin(phi), z};
  }
  uint32_t below(uint32_t n) { return uint32_t(next() % n); }

 private:
  uint64_t s_;
};

// Error of a hit distance against the reference, relative to the size of the coordinates the
// kernel computed with (origin and hit point): float kernels are accurate to a few ulps of that.
inline double t_error(const Ray& ray, double t, double t_ref) {
  const DVec3 o(ray.org), d(ray.dir);
  const double scale = std::max({std::fabs(o.x), std::fabs(o.y), std::fabs(o.z),
                                 glm::length(o + t_ref * d), 1e-30});
  return std::fabs(t - t_ref) * glm::length(d) / scale;
}

// Stated bound on t_error for triangle and polygon hits: 2^7 float epsilons. Tallies record
// errors as fractions of their bound, so every case's worst error fails above 1.
inline constexpr double kTriangleTBound = 128.0 * 0x1.0p-24;
// Whether `t` lies within the triangle bound of the ray's interval ends, where float and
// double may legitimately decide hit/miss differently.
inline bool at_interval_end(const Ray& ray, double t) {
  const DVec3 o(ray.org), d(ray.dir);
  const double scale = std::max({std::fabs(o.x), std::fabs(o.y), std::fabs(o.z),
                                 glm::length(o + t * d), 1e-30});
  const double slack = kTriangleTBound * scale / glm::length(d);
  return std::fabs(t - double(ray.tmin)) <= slack || std::fabs(t - double(ray.tmax)) <= slack;
}
// The bound grows as 1/cos of the angle between ray and surface normal: a position error of
// the plane turns into a t error that much larger (cosine from the reference, floored at 1e-3).
inline double triangle_t_ratio(const Ray& ray, double t, const RefHit& ref) {
  return t_error(ray, t, ref.t) * std::max(ref.cos, 1e-3) / kTriangleTBound;
}

// Stated bound on |t - t_ref| for a sphere hit (unit direction assumed after scaling): the
// float kernel rounds f = org - center at the scale of both (e), its perpendicular distance at
// the scale of |f|, and near tangency the square root turns an error δ of the discriminant
// into sqrt(δ): 16·e·S + sqrt(16·e·S·r) with S = |org| + |center| + |f| (max norms).
inline double sphere_t_bound(const Ray& ray, Vec3 center, float radius) {
  const double e = 0x1.0p-24;
  auto norm = [](DVec3 v) { return std::max({std::fabs(v.x), std::fabs(v.y), std::fabs(v.z)}); };
  const DVec3 o(ray.org), c(center);
  const double S = norm(o) + norm(c) + glm::length(o - c);
  return (16.0 * e * S + std::sqrt(16.0 * e * S * double(radius))) / glm::length(DVec3(ray.dir));
}
inline double sphere_t_ratio(const Ray& ray, double t, double t_ref, Vec3 center, float radius) {
  return std::fabs(t - t_ref) / sphere_t_bound(ray, center, radius);
}

// Runs `fn(variant, tally, note)` for each variant, records each tally under `case_name` and
// expects zero failures from every exact strategy (Embree's numbers are recorded only).
template <class Fn>
void for_each_variant(const std::string& case_name, const std::vector<StrategyVariant>& variants,
                      Fn&& fn) {
  for (const StrategyVariant& v : variants) {
    Tally tally;
    std::string note;
    fn(v, tally, note);
    stability_log().add(case_name, v.label(), tally, v.exact(), note);
    if (v.exact()) {
      EXPECT_EQ(tally.failures, 0u) << case_name << " / " << v.label() << ": " << tally.failures
                                    << " of " << tally.rays << " rays; first: "
                                    << tally.first_failure;
    }
  }
}

inline std::string describe(const Ray& r) {
  char buf[256];
  std::snprintf(buf, sizeof buf, "org (%a %a %a) dir (%a %a %a) [%a, %a]", r.org.x, r.org.y,
                r.org.z, r.dir.x, r.dir.y, r.dir.z, r.tmin, r.tmax);
  return buf;
}

inline std::string versus(const Hit& h, const RefHit& ref) {
  char buf[160];
  std::snprintf(buf, sizeof buf, " got prim %d t %.9g, reference prim %d t %.17g", int(h.prim),
                double(h.t), int(ref.prim), ref.t);
  return buf;
}

}  // namespace cb::test
