// Watertight ray/triangle test (Woop, Benthin & Wald 2013): vertices are sheared into the ray's
// frame so that the three edge functions are computed identically for triangles that share an
// edge. A ray through a shared edge or vertex therefore hits at least one of the triangles,
// never neither.
//
// Float alone is not enough: on a long sliver with a vertex far along the ray the edge
// functions carry absolute errors that t = (u·az + v·bz + w·cz) / det multiplies by the
// vertices' depths, and t can come out on the wrong side of the origin (a false hit outside
// the triangle's box, found by fuzz_nff). So the float result is kept only when a bound on its
// rounding (pbrt-v4's edge-function bound, Pharr et al. 2023 §6.8.4, with a t bound that uses
// the cancellation t = t* + Σ δe_i (z_i − t*) / det) proves the edge signs and a relative
// t error of at most kKernelTRelError; otherwise everything is recomputed in double, and a hit
// whose t even double cannot pin down to that precision is reported as a miss. Slab tests
// rely on that t precision (core/ray_box.hpp), so every strategy can cull soundly.
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/prepared_ray.hpp"
#include "core/ray_box.hpp"
#include "scene/primitives.hpp"

namespace cb {

struct TriangleHit {
  float t, u, v;  // u, v: weights of v1 and v2
};

namespace detail {

template <class T>
constexpr T gamma_of(int n) {
  constexpr T eps = std::numeric_limits<T>::epsilon() * T(0.5);
  return (n * eps) / (1 - n * eps);
}

template <class T>
T max3(T a, T b, T c) {
  return std::max(a, std::max(b, c));
}

// The shared body in precision T. Returns 1 for a proven hit, 0 for a miss, -1 when the
// rounding bound cannot prove the answer (never for T = double: there the doubt is a miss).
template <class T>
int triangle_in(const Vec3& v0, const Vec3& v1, const Vec3& v2, Side side, const PreparedRay& r,
                float tmin, float tmax, TriangleHit& out) {
  constexpr bool fallback = std::is_same_v<T, float>;
  const int kx = r.kx, ky = r.ky, kz = r.kz;
  // The shear in T: the float constants for the fast path, recomputed for the fallback.
  const T sx = fallback ? T(r.sx) : T(r.dir[kx]) / T(r.dir[kz]);
  const T sy = fallback ? T(r.sy) : T(r.dir[ky]) / T(r.dir[kz]);
  const T sz = fallback ? T(r.sz) : T(1) / T(r.dir[kz]);
  const auto rel = [&](const Vec3& p, int k) { return T(p[k]) - T(r.org[k]); };
  const T a_z = rel(v0, kz), b_z = rel(v1, kz), c_z = rel(v2, kz);
  const T ax = rel(v0, kx) - sx * a_z, ay = rel(v0, ky) - sy * a_z;
  const T bx = rel(v1, kx) - sx * b_z, by = rel(v1, ky) - sy * b_z;
  const T cx = rel(v2, kx) - sx * c_z, cy = rel(v2, ky) - sy * c_z;
  const T u = cx * by - cy * bx;
  const T v = ax * cy - ay * cx;
  const T w = bx * ay - by * ax;
  // Bound on the edge functions' rounding (translation, shear, products, difference).
  const T az = sz * a_z, bz = sz * b_z, cz = sz * c_z;
  const T max_x = max3(std::abs(ax), std::abs(bx), std::abs(cx));
  const T max_y = max3(std::abs(ay), std::abs(by), std::abs(cy));
  const T max_z = max3(std::abs(az), std::abs(bz), std::abs(cz));
  const T delta_x = gamma_of<T>(5) * (max_x + max_z), delta_y = gamma_of<T>(5) * (max_y + max_z);
  const T delta_e = 2 * (gamma_of<T>(2) * max_x * max_y + delta_y * max_x + delta_x * max_y);
  const bool mixed = (u < 0 || v < 0 || w < 0) && (u > 0 || v > 0 || w > 0);
  if (mixed) {
    // A miss is proven by one edge clearly positive and another clearly negative.
    const bool proven = max3(u, v, w) > delta_e && std::min(u, std::min(v, w)) < -delta_e;
    return proven || !fallback ? 0 : -1;
  }
  if (fallback && std::min(std::abs(u), std::min(std::abs(v), std::abs(w))) <= delta_e) return -1;
  const T det = u + v + w;
  if (det == 0) return 0;
  // det > 0: the ray sees the front (counter-clockwise) side.
  if (side == Side::front && det < 0) return 0;
  if (side == Side::back && det > 0) return 0;
  const T inv_det = T(1) / det;
  const T t = (u * az + v * bz + w * cz) * inv_det;
  const T sum_e = std::abs(u) + std::abs(v) + std::abs(w);
  const T spread = std::abs(az - t) + std::abs(bz - t) + std::abs(cz - t);
  // Edge errors move t by Σ δe_i (z_i − t) / det; the z rounding, the sums and the division
  // add a few ulps of max_z and t. Doubled for the rounding of the bound itself.
  const T delta_t = 2 * ((delta_e * spread + (2 * gamma_of<T>(3) * max_z +
                                              gamma_of<T>(3) * std::abs(t)) * sum_e) *
                             std::abs(inv_det) +
                         gamma_of<T>(1) * std::abs(t));
  // Relative to t, or (for a hit at the origin, t ~ 0) to the triangle's middle vertex depth,
  // which a far vertex alone cannot inflate.
  const T za = std::abs(az), zb = std::abs(bz), zc = std::abs(cz);
  const T mid_z = std::max(std::min(za, zb), std::min(std::max(za, zb), zc));
  if (!(delta_t <= T(kKernelTRelError) * std::max(std::abs(t), mid_z * T(0x1p-24))))
    return fallback ? -1 : 0;
  const float tf = float(t);
  if (!(tf >= tmin && tf <= tmax)) return 0;
  out = {tf, float(v * inv_det), float(w * inv_det)};
  return 1;
}

}  // namespace detail

// True with `out` filled when the ray hits the triangle's visible side(s) at t in [tmin, tmax].
// Front = the side from which v0, v1, v2 run counter-clockwise.
inline bool intersect_triangle(const Vec3& v0, const Vec3& v1, const Vec3& v2, Side side,
                               const PreparedRay& r, float tmin, float tmax, TriangleHit& out) {
  const int fast = detail::triangle_in<float>(v0, v1, v2, side, r, tmin, tmax, out);
  if (fast >= 0) return fast == 1;
  return detail::triangle_in<double>(v0, v1, v2, side, r, tmin, tmax, out) == 1;
}

}  // namespace cb
