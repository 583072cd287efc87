// The ray/box slab test, robust by construction: zero and negative-zero direction components
// give ±inf reciprocals whose 0·inf NaNs are discarded by the comparison order (Williams et
// al. 2005), and the far distance is widened by 2·gamma(3) so that rounding can never cull a box
// the ray really enters (Ize 2013, "Robust BVH Ray Traversal"). The near distance is narrowed
// by the same 2·gamma(3) plus kKernelTRelError, the t error a primitive kernel may carry: a box
// is then never culled against the closest-hit bound best.t while a primitive inside it could
// still hit at t <= best.t — in particular not on an exact tie at the box's entry plane, which
// the lower id must win (found by fuzz_obj on coincident quads, whose flat boxes' entry rounded
// one ulp above the other quad's t).
#pragma once

#include "core/bounds.hpp"
#include "core/prepared_ray.hpp"

namespace cb {

// A margin for the relative error of the t that a primitive kernel reports (a few ulps on all
// but pathological triangles; 2^-16 is ~500 ulps). The triangle kernel keeps its float t only
// within this bound and recomputes it in double otherwise (scene/ray_triangle.hpp).
inline constexpr float kKernelTRelError = 0x1p-16f;
inline constexpr float kSlabFarScale = 1.0f + 2.0f * gamma_bound(3);
inline constexpr float kSlabNearScale = 1.0f - 2.0f * gamma_bound(3) - kKernelTRelError;

// Keeps `acc` when `x` is NaN: the order of the operands is the point.
inline float max_keep(float x, float acc) { return x > acc ? x : acc; }
inline float min_keep(float x, float acc) { return x < acc ? x : acc; }

// Entry distance in `tnear` when the ray's [tmin, tmax] interval overlaps the box.
inline bool slab_test(const Box3& b, const PreparedRay& r, float tmax, float& tnear) {
  float t0 = r.tmin, t1 = tmax;
  for (int a = 0; a < 3; ++a) {
    const float near = ((r.sign[a] ? b.hi[a] : b.lo[a]) - r.org[a]) * r.inv_dir[a];
    const float far = ((r.sign[a] ? b.lo[a] : b.hi[a]) - r.org[a]) * r.inv_dir[a];
    t0 = max_keep(near * kSlabNearScale, t0);
    t1 = min_keep(far * kSlabFarScale, t1);
  }
  tnear = t0;
  return t0 <= t1;
}

}  // namespace cb
