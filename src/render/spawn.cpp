#include "render/spawn.hpp"

#include <cmath>

namespace cb {

Vec3 offset_ray_origin(Vec3 p, Vec3 err, Vec3 n, Vec3 w) {
  const float d = glm::dot(glm::abs(n), err);
  Vec3 offset = d * n;
  if (glm::dot(w, n) < 0.0f) offset = -offset;
  Vec3 po = p + offset;
  // The addition rounds to nearest, possibly back toward the surface: step one ulp away.
  for (int i = 0; i < 3; ++i) {
    if (offset[i] > 0.0f) po[i] = std::nextafter(po[i], kInf);
    else if (offset[i] < 0.0f) po[i] = std::nextafter(po[i], -kInf);
  }
  return po;
}

Ray spawn_ray(const SurfacePoint& s, Vec3 dir) {
  Ray r;
  r.org = offset_ray_origin(s.p, s.err, s.ng, dir);
  r.dir = dir;
  r.tmin = 0.0f;
  r.tmax = kInf;
  return r;
}

Ray spawn_ray_to(const SurfacePoint& s, Vec3 target) {
  Ray r;
  r.org = offset_ray_origin(s.p, s.err, s.ng, target - s.p);
  const Vec3 d = target - r.org;
  const float dist = glm::length(d);
  r.dir = dist > 0.0f ? d / dist : s.nf;
  r.tmin = 0.0f;
  r.tmax = dist;
  return r;
}

}  // namespace cb
