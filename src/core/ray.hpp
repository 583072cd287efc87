// A ray with its valid interval [tmin, tmax], and the hit record every strategy returns.
#pragma once

#include <cstdint>

#include "core/math.hpp"

namespace cb {

struct Ray {
  Vec3 org{0.0f};
  float tmin = 0.0f;
  Vec3 dir{0.0f, 0.0f, 1.0f};
  float tmax = kInf;
};

inline constexpr uint32_t kNoPrim = 0xffffffffu;

// Closest-hit result. `sub` is the triangle of a polygon's triangulation that was hit; u, v are
// barycentric coordinates on that triangle (for spheres and cones they are unused).
struct Hit {
  float t = kInf;
  uint32_t prim = kNoPrim;
  float u = 0.0f, v = 0.0f;
  uint32_t sub = 0;
  bool found() const { return prim != kNoPrim; }
};

// The closest-hit order: smaller t first, ties to the lower primitive id (DESIGN.md rule 2).
inline bool closer(float t, uint32_t prim, const Hit& best) {
  return t < best.t || (t == best.t && prim < best.prim);
}

// A ray is valid when its origin and direction are finite, the direction is non-zero and the
// interval is not NaN and starts at tmin >= 0 (as in Embree, which aborts on a negative tnear,
// and as the slab test's rounding widening assumes). Strategies reject others at the API (the
// renderer never makes them).
inline bool is_valid(const Ray& r) {
  return is_finite(r.org) && is_finite(r.dir) && (r.dir.x != 0 || r.dir.y != 0 || r.dir.z != 0) &&
         r.tmin >= 0.0f && !std::isnan(r.tmax);
}

}  // namespace cb
