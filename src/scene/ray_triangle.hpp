// Watertight ray/triangle test (Woop, Benthin & Wald 2013): vertices are sheared into the ray's
// frame so that the three edge functions are computed identically for triangles that share an
// edge; an exact zero is recomputed in double. A ray through a shared edge or vertex therefore
// hits at least one of the triangles, never neither.
//
// The hit's t = (u·az + v·bz + w·cz) / det is not always good enough in float: the edge
// functions' rounding is multiplied by the vertices' depths, so on a sliver with a far vertex,
// or for a ray starting next to the triangle's plane, t can land on the wrong side of the
// origin (a false hit: found by fuzz_nff, and on SPD gears, whose ear-clipped faces have long
// slivers, as a ray leaving a face "hitting" it again at t = +9e-7 where the plane is at
// -1e-6). So on the hit path the float t's rounding is bounded (pbrt-v4's bound, Pharr et al.
// 2023 §6.8.4; with all edge functions of det's sign, Σ|e_i| = |det|), and where that bound
// exceeds kKernelTRelError·|t| (the slab test's margin, core/ray_box.hpp), t is recomputed
// from the plane in double, whose error does not grow with the far vertex. The inside test,
// which decides watertightness, is unchanged.
#pragma once

#include <algorithm>
#include <cmath>

#include "core/math.hpp"
#include "core/prepared_ray.hpp"
#include "core/ray_box.hpp"
#include "scene/primitives.hpp"

namespace cb {

struct TriangleHit {
  float t, u, v;  // u, v: weights of v1 and v2
};

namespace detail {

inline float max_abs3(float a, float b, float c) {
  return std::max(std::fabs(a), std::max(std::fabs(b), std::fabs(c)));
}

// t where the ray meets the triangle's plane, in double from the float vertices: its error is
// a few double ulps of |v0 - org| whatever the triangle's shape.
inline double plane_t(const Vec3& v0, const Vec3& v1, const Vec3& v2, const PreparedRay& r) {
  const DVec3 p0(v0);
  const DVec3 n = glm::cross(DVec3(v1) - p0, DVec3(v2) - p0);
  return glm::dot(n, p0 - DVec3(r.org)) / glm::dot(n, DVec3(r.dir));
}

}  // namespace detail

// The kernel's first half: the vertices relative to the origin, sheared into the ray's frame,
// and the edge functions in float. Split off so that a SIMD pass can compute it for several
// triangles with the same operations (bvh/wide_leaf_blocks.hpp) and hand it to the second half.
struct TriangleEdges {
  float ax, ay, bx, by, cx, cy;  // sheared x, y of v0, v1, v2
  float az, bz, cz;              // their kz coordinates relative to the origin (not yet scaled)
  float u, v, w;                 // edge functions, before an exact zero is recomputed in double
};

[[gnu::always_inline]] inline TriangleEdges triangle_edges(const Vec3& v0, const Vec3& v1, const Vec3& v2,
                                    const PreparedRay& r) {
  // Plain arrays, indexed by the ray's axes: glm's operator[] is a switch, which GCC compiles
  // to branches that incoherent rays mispredict. The same subtractions.
  const float a[3] = {v0.x - r.org.x, v0.y - r.org.y, v0.z - r.org.z};
  const float b[3] = {v1.x - r.org.x, v1.y - r.org.y, v1.z - r.org.z};
  const float c[3] = {v2.x - r.org.x, v2.y - r.org.y, v2.z - r.org.z};
  TriangleEdges e;
  e.ax = a[r.kx] - r.sx * a[r.kz], e.ay = a[r.ky] - r.sy * a[r.kz];
  e.bx = b[r.kx] - r.sx * b[r.kz], e.by = b[r.ky] - r.sy * b[r.kz];
  e.cx = c[r.kx] - r.sx * c[r.kz], e.cy = c[r.ky] - r.sy * c[r.kz];
  e.az = a[r.kz], e.bz = b[r.kz], e.cz = c[r.kz];
  e.u = e.cx * e.by - e.cy * e.bx;
  e.v = e.ax * e.cy - e.ay * e.cx;
  e.w = e.bx * e.ay - e.by * e.ax;
  return e;
}

// True with `out` filled when the ray hits the triangle's visible side(s) at t in [tmin, tmax],
// from the first half `e` of this triangle and ray. Front = the side from which v0, v1, v2 run
// counter-clockwise. Always inlined: the whole kernel below stays one function, as it was
// before the split.
[[gnu::always_inline]] inline bool intersect_triangle(const Vec3& v0, const Vec3& v1,
                                                      const Vec3& v2, Side side,
                                                      const PreparedRay& r, float tmin,
                                                      float tmax, const TriangleEdges& e,
                                                      TriangleHit& out) {
  const float ax = e.ax, ay = e.ay, bx = e.bx, by = e.by, cx = e.cx, cy = e.cy;
  float u = e.u, v = e.v, w = e.w;
  if (u == 0.0f || v == 0.0f || w == 0.0f) {
    u = float(double(cx) * double(by) - double(cy) * double(bx));
    v = float(double(ax) * double(cy) - double(ay) * double(cx));
    w = float(double(bx) * double(ay) - double(by) * double(ax));
  }
  if ((u < 0.0f || v < 0.0f || w < 0.0f) && (u > 0.0f || v > 0.0f || w > 0.0f)) return false;
  const float det = u + v + w;
  // A NaN or infinite det means an edge function left float range (coordinates near 1e19 and
  // beyond, which the loaders refuse): no hit can be proven, and the sign test above lets NaN
  // through.
  if (det == 0.0f || !(std::fabs(det) < kInf)) return false;
  // det > 0: the ray sees the front (counter-clockwise) side.
  if (side == Side::front && det < 0.0f) return false;
  if (side == Side::back && det > 0.0f) return false;
  const float az = r.sz * e.az, bz = r.sz * e.bz, cz = r.sz * e.cz;
  const float inv_det = 1.0f / det;
  float t = (u * az + v * bz + w * cz) * inv_det;
  // The bound on t's rounding: the sheared coordinates' (delta_x, delta_y), the edge functions'
  // (delta_e), and what they do to t (moved by Σ δe_i (z_i − t) / det), doubled for the
  // rounding of the bound itself.
  const float max_x = detail::max_abs3(ax, bx, cx), max_y = detail::max_abs3(ay, by, cy);
  const float max_z = detail::max_abs3(az, bz, cz);
  const float delta_x = gamma_bound(5) * (max_x + max_z), delta_y = gamma_bound(5) * (max_y + max_z);
  const float delta_e = 2.0f * (gamma_bound(2) * max_x * max_y + delta_y * max_x + delta_x * max_y);
  const float spread = std::fabs(az - t) + std::fabs(bz - t) + std::fabs(cz - t);
  const float delta_t = 2.0f * (delta_e * spread * std::fabs(inv_det) + 2.0f * gamma_bound(3) * max_z +
                                gamma_bound(3) * std::fabs(t)) + gamma_bound(1) * std::fabs(t);
  // An overflowed t (inf, or NaN) passes no proof either: the plane gives it in double.
  if (!(delta_t <= kKernelTRelError * std::fabs(t) && std::fabs(t) < kInf))
    t = float(detail::plane_t(v0, v1, v2, r));
  // t < inf: a plane beyond float range is no hit, even for a ray with tmax = inf.
  if (!(t >= tmin && t <= tmax && t < kInf)) return false;
  out = {t, v * inv_det, w * inv_det};
  return true;
}

// The whole kernel.
inline bool intersect_triangle(const Vec3& v0, const Vec3& v1, const Vec3& v2, Side side,
                               const PreparedRay& r, float tmin, float tmax, TriangleHit& out) {
  return intersect_triangle(v0, v1, v2, side, r, tmin, tmax, triangle_edges(v0, v1, v2, r), out);
}

// The kernel on anything with v0, v1, v2 and side; with `edges` too, from its first half.
template <class Triangle>
inline bool intersect_triangle(const Triangle& t, const PreparedRay& r, float tmin, float tmax,
                               TriangleHit& out) {
  if constexpr (requires { t.edges; })
    return intersect_triangle(t.v0, t.v1, t.v2, t.side, r, tmin, tmax, t.edges, out);
  else
    return intersect_triangle(t.v0, t.v1, t.v2, t.side, r, tmin, tmax, out);
}

}  // namespace cb
