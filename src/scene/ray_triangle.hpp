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

// True with `out` filled when the ray hits the triangle's visible side(s) at t in [tmin, tmax].
// Front = the side from which v0, v1, v2 run counter-clockwise.
inline bool intersect_triangle(const Vec3& v0, const Vec3& v1, const Vec3& v2, Side side,
                               const PreparedRay& r, float tmin, float tmax, TriangleHit& out) {
  const Vec3 a = v0 - r.org, b = v1 - r.org, c = v2 - r.org;
  const float ax = a[r.kx] - r.sx * a[r.kz], ay = a[r.ky] - r.sy * a[r.kz];
  const float bx = b[r.kx] - r.sx * b[r.kz], by = b[r.ky] - r.sy * b[r.kz];
  const float cx = c[r.kx] - r.sx * c[r.kz], cy = c[r.ky] - r.sy * c[r.kz];
  float u = cx * by - cy * bx;
  float v = ax * cy - ay * cx;
  float w = bx * ay - by * ax;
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
  const float az = r.sz * a[r.kz], bz = r.sz * b[r.kz], cz = r.sz * c[r.kz];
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

}  // namespace cb
