// Ray/sphere test that keeps precision far from the origin and at grazing angles (Haines et
// al., Ray Tracing Gems ch. 7): the discriminant is computed from the perpendicular distance of
// the centre to the ray line, and the two roots from the numerically stable pair c/q, q/a.
#pragma once

#include <cmath>

#include "core/prepared_ray.hpp"
#include "scene/primitives.hpp"

namespace cb {

inline bool intersect_sphere(const Vec3& center, float radius, Side side, const PreparedRay& r,
                             float tmin, float tmax, float& t_out) {
  const Vec3 f = r.org - center;
  const float a = glm::dot(r.dir, r.dir);
  const float b = -glm::dot(f, r.dir);
  const Vec3 l = f + (b / a) * r.dir;
  const float r2 = radius * radius;
  const float disc = r2 - glm::dot(l, l);
  if (!(disc >= 0.0f)) return false;
  const float c = glm::dot(f, f) - r2;
  const float q = b + std::copysign(std::sqrt(a * disc), b);
  float t0, t1;
  if (q == 0.0f) {
    t0 = t1 = 0.0f;  // b = 0 and tangent: the origin lies on the sphere's tangent point
  } else {
    t0 = c / q;
    t1 = q / a;
    if (t0 > t1) std::swap(t0, t1);
  }
  // t0 enters the sphere (front = outside), t1 leaves it (back = inside).
  if (side != Side::back && t0 >= tmin && t0 <= tmax) {
    t_out = t0;
    return true;
  }
  if (side != Side::front && t1 >= tmin && t1 <= tmax) {
    t_out = t1;
    return true;
  }
  return false;
}

}  // namespace cb
