#include "scene/camera.hpp"

#include <algorithm>

namespace cb {

CameraFrame::CameraFrame(const Camera& c, int samples_x, int samples_y)
    : origin(c.from), nx(samples_x), ny(samples_y), hither(c.hither) {
  forward = glm::normalize(c.at - c.from);
  right = glm::normalize(glm::cross(forward, c.up));
  up = glm::cross(right, forward);
  const float t = std::tan(glm::radians(c.fov_deg) * 0.5f);
  // NFF's aspect is 1; for other shapes the angle spans the longer side.
  const float span_x = float(std::max(nx - 1, 1));
  const float span_y = float(std::max(ny - 1, 1));
  const float longest = std::max(span_x, span_y);
  scale_x = t * span_x / longest;
  scale_y = t * span_y / longest;
}

Vec3 CameraFrame::direction(float sx, float sy) const {
  const float px = nx > 1 ? 2.0f * sx / float(nx - 1) - 1.0f : 0.0f;
  const float py = ny > 1 ? 1.0f - 2.0f * sy / float(ny - 1) : 0.0f;
  return glm::normalize(forward + scale_x * px * right + scale_y * py * up);
}

Ray CameraFrame::eye_ray(float sx, float sy) const {
  Ray r;
  r.org = origin;
  r.dir = direction(sx, sy);
  r.tmin = hither / glm::dot(r.dir, forward);
  r.tmax = kInf;
  return r;
}

}  // namespace cb
