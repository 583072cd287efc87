// The sphere lanes of the leaf blocks (bvh/wide_leaf_blocks.hpp): a SIMD pass of
// intersect_sphere's first half (scene/ray_sphere.hpp) that rejects the lanes whose
// discriminant says the ray's line misses the sphere, and the scalar closest-hit and occlusion
// steps for the other lanes, from the block's copy of the sphere.
#pragma once

#include <cstdint>

#include "bvh/wide_leaf_blocks.hpp"
#include "core/stats.hpp"
#include "scene/ray_sphere.hpp"

namespace cb {

// The lanes whose sphere intersect_sphere rejects by !(disc >= 0), for any interval. The pass
// performs the kernel's IEEE single operations in its order (glm::dot on a vec3 is
// (x * x' + y * y') + z * z', glm's `s * v` is s * v[i], and -0 - x is -x exactly, zeros
// included), so disc is the kernel's bit for bit, NaN where it is NaN.
template <class V4>
[[gnu::always_inline]] inline uint32_t sphere_misses(const TriangleBlock& b, const LeafRay<V4>& r) {
  using V = typename V4::V;
  auto dot = [](V ax, V ay, V az, V bx, V by, V bz) {
    return V4::add(V4::add(V4::mul(ax, bx), V4::mul(ay, by)), V4::mul(az, bz));
  };
  const V fx = V4::sub(r.px, V4::load(b.v[0][0]));  // f = r.org - center
  const V fy = V4::sub(r.py, V4::load(b.v[0][1]));
  const V fz = V4::sub(r.pz, V4::load(b.v[0][2]));
  const V neg_b = V4::sub(V4::splat(-0.0f), dot(fx, fy, fz, r.dx, r.dy, r.dz));  // b
  const V s = V4::div(neg_b, r.a);                                                // b / a
  const V lx = V4::add(fx, V4::mul(s, r.dx));  // l = f + (b / a) * dir
  const V ly = V4::add(fy, V4::mul(s, r.dy));
  const V lz = V4::add(fz, V4::mul(s, r.dz));
  const V radius = V4::load(b.v[1][0]);
  const V disc = V4::sub(V4::mul(radius, radius), dot(lx, ly, lz, lx, ly, lz));
  return ~V4::le_mask(V4::splat(0.0f), disc) & 0xfu;  // ordered <=: NaN is rejected too
}

// PrimitiveSet::intersect for sphere `id`, from block lane i: the same test, counts and Hit.
template <class Stats>
inline bool intersect_leaf_sphere(const TriangleBlock& b, uint32_t i, uint32_t id,
                                  const PreparedRay& r, Hit& best, Stats& stats) {
  if constexpr (Stats::counting) stats.add(Counter::prim_sphere);
  Hit h;
  if (!intersect_sphere(b.sphere_center(i), b.sphere_radius(i), b.side[i], r, r.tmin, best.t, h.t))
    return false;
  if constexpr (Stats::counting) stats.add(Counter::hit_sphere);
  if (!closer(h.t, id, best)) return false;
  h.prim = id;
  best = h;
  return true;
}

// PrimitiveSet::occludes for the sphere of block lane i.
template <class Stats>
inline bool occludes_leaf_sphere(const TriangleBlock& b, uint32_t i, const PreparedRay& r,
                                 Stats& stats) {
  if constexpr (Stats::counting) stats.add(Counter::prim_sphere);
  float t;
  if (!intersect_sphere(b.sphere_center(i), b.sphere_radius(i), b.side[i], r, r.tmin, r.tmax, t))
    return false;
  if constexpr (Stats::counting) stats.add(Counter::hit_sphere);
  return true;
}

}  // namespace cb
