#include "render/pixel_cone.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace cb {

ConeQuery pixel_cone(const CameraFrame& frame, int x, int y, double spread) {
  const double side = 2.0 * double(std::max(frame.scale_x, frame.scale_y)) /
                      double(std::max(1, std::max(frame.nx, frame.ny) - 1));
  const Ray r = frame.eye_ray(float(x), float(y));
  const double cos_theta = std::clamp(double(glm::dot(r.dir, frame.forward)), 0.0, 1.0);
  const double half = spread * side * std::pow(cos_theta, 1.5) / std::sqrt(std::numbers::pi);
  ConeQuery q = cone_from_angle(DVec3(r.org), DVec3(r.dir), std::atan(half) * 180.0 / std::numbers::pi);
  q.tmin = double(r.tmin);
  return q;
}

}  // namespace cb
