#include "io/scene_checks.hpp"

#include <cmath>

#include "scene/triangulate.hpp"

namespace cb {

const char* polygon_problem(std::span<const Vec3> vertices) {
  if (vertices.size() < 3) return "polygon needs at least 3 vertices";
  for (const Vec3& v : vertices)
    if (!is_finite(v)) return "polygon vertex is not finite";
  // The same area test PrimitiveSet's triangulation applies, so a polygon accepted here is
  // always triangulated later.
  const double len = glm::length(newell_normal(vertices));
  if (!(len > 0.0) || !std::isfinite(len)) return "polygon has zero area";
  return nullptr;
}

const char* sphere_problem(Vec3 center, float radius) {
  if (!is_finite(center) || !std::isfinite(radius)) return "sphere is not finite";
  if (!(radius > 0.0f)) return "sphere radius must not be zero";
  return nullptr;
}

const char* cone_problem(Vec3 base, float base_radius, Vec3 apex, float apex_radius) {
  if (!is_finite(base) || !is_finite(apex) || !std::isfinite(base_radius) ||
      !std::isfinite(apex_radius))
    return "cone is not finite";
  if (base_radius < 0.0f || apex_radius < 0.0f) return "cone radius is negative";
  if (base == apex) return "cone base and apex coincide";
  if (base_radius == 0.0f && apex_radius == 0.0f) return "cone has both radii zero";
  return nullptr;
}

const char* camera_problem(const Camera& c) {
  if (!is_finite(c.from) || !is_finite(c.at) || !is_finite(c.up) || !std::isfinite(c.fov_deg) ||
      !std::isfinite(c.hither) || !std::isfinite(c.aperture) || !std::isfinite(c.focal_distance))
    return "camera is not finite";
  if (c.from == c.at) return "camera 'from' and 'at' coincide";
  const DVec3 d = DVec3(c.at) - DVec3(c.from);
  if (glm::length(glm::cross(d, DVec3(c.up))) == 0.0) return "camera 'up' is parallel to the view direction";
  if (!(c.fov_deg > 0.0f && c.fov_deg < 180.0f)) return "camera angle must be in (0, 180) degrees";
  if (c.hither < 0.0f) return "camera hither must not be negative";
  if (c.width <= 0 || c.height <= 0) return "camera resolution must be positive";
  if (c.aperture < 0.0f || c.focal_distance < 0.0f) return "camera aperture and focal distance must not be negative";
  return nullptr;
}

}  // namespace cb
