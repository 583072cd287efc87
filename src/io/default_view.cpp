// Framing a scene from its bounds: the bounding sphere fits the field of view; the light sits
// above the eye so the visible side is lit.
#include "io/default_view.hpp"

#include <algorithm>

namespace cb {
namespace {

float bounding_radius(const Box3& b) {
  const float r = b.empty() ? 1.0f : 0.5f * glm::length(b.extent());
  return r > 0.0f ? r : 1.0f;
}

}  // namespace

Camera camera_for_bounds(const Box3& bounds) {
  Camera c;
  const Vec3 centre = bounds.empty() ? Vec3(0.0f) : bounds.center();
  const float r = bounding_radius(bounds);
  // Far enough that the bounding sphere fits the field of view, from slightly above and right
  // so that boxes aligned to the axes do not look flat.
  const float dist = 1.1f * r / std::sin(glm::radians(c.fov_deg) * 0.5f);
  c.at = centre;
  c.from = centre + dist * glm::normalize(Vec3(0.3f, 0.4f, 1.0f));
  c.up = Vec3(0.0f, 1.0f, 0.0f);
  c.hither = std::max(1e-3f, 1e-4f * dist);
  return c;
}

PointLight light_for_view(const Camera& camera, const Box3& bounds) {
  PointLight l;
  // Above the eye's shoulder: the visible side is lit and shadows fall behind objects.
  l.position = camera.from + bounding_radius(bounds) * glm::normalize(camera.up);
  return l;
}

}  // namespace cb
