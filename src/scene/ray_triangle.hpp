// Watertight ray/triangle test (Woop, Benthin & Wald 2013): vertices are sheared into the ray's
// frame so that the three edge functions are computed identically for triangles that share an
// edge; an exact zero is recomputed in double. A ray through a shared edge or vertex therefore
// hits at least one of the triangles, never neither.
#pragma once

#include "core/prepared_ray.hpp"
#include "scene/primitives.hpp"

namespace cb {

struct TriangleHit {
  float t, u, v;  // u, v: weights of v1 and v2
};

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
  if (det == 0.0f) return false;
  // det > 0: the ray sees the front (counter-clockwise) side.
  if (side == Side::front && det < 0.0f) return false;
  if (side == Side::back && det > 0.0f) return false;
  const float az = r.sz * a[r.kz], bz = r.sz * b[r.kz], cz = r.sz * c[r.kz];
  const float inv_det = 1.0f / det;
  const float t = (u * az + v * bz + w * cz) * inv_det;
  if (!(t >= tmin && t <= tmax)) return false;
  out = {t, v * inv_det, w * inv_det};
  return true;
}

}  // namespace cb
