#include "scene/cone_coverage.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include "core/prepared_ray.hpp"
#include "scene/disc_area.hpp"

namespace cb {

namespace {

// The distance from the virtual apex (where the cone's surface lines meet) to the apex, or
// +inf for a cylinder (no virtual apex: the projection is along the axis).
double virtual_apex_distance(const ConeSpec& cone) {
  if (!(cone.tan_half_angle > 0.0)) return std::numeric_limits<double>::infinity();
  return cone.start_radius / cone.tan_half_angle;
}

// Sutherland-Hodgman: the part of the polygon where a x + b y + c t + d >= 0 (coordinates
// x, y, t in the cone's basis). A concave polygon may come out with edges that run back and
// forth along the plane; their signed areas cancel, which is all the area sum needs.
void clip(std::vector<DVec3>& polygon, std::vector<DVec3>& scratch, const glm::dvec4& plane) {
  scratch.clear();
  const size_t n = polygon.size();
  const auto side = [&](const DVec3& p) { return glm::dot(DVec3(plane), p) + plane.w; };
  for (size_t i = 0; i < n; ++i) {
    const DVec3& p = polygon[i];
    const DVec3& q = polygon[(i + 1) % n];
    const double fp = side(p), fq = side(q);
    if (fp >= 0.0) scratch.push_back(p);
    if ((fp >= 0.0) != (fq >= 0.0)) scratch.push_back(p + (q - p) * (fp / (fp - fq)));
  }
  polygon.swap(scratch);
}

// Newell's normal (not normalised): robust for concave polygons and repeated vertices.
DVec3 newell_normal(std::span<const DVec3> polygon) {
  DVec3 n(0.0);
  const size_t count = polygon.size();
  for (size_t i = 0; i < count; ++i) {
    const DVec3& p = polygon[i];
    const DVec3& q = polygon[(i + 1) % count];
    n += DVec3((p.y - q.y) * (p.z + q.z), (p.z - q.z) * (p.x + q.x), (p.x - q.x) * (p.y + q.y));
  }
  return n;
}

}  // namespace

void cone_basis(const DVec3& axis, DVec3& u, DVec3& v) {
  // Duff et al., "Building an orthonormal basis, revisited" (JCGT 2017): no branch but the
  // sign, and no loss of precision near either pole.
  const double sign = std::copysign(1.0, axis.z);
  const double a = -1.0 / (sign + axis.z);
  const double b = axis.x * axis.y * a;
  u = DVec3(1.0 + sign * axis.x * axis.x * a, sign * b, -sign * axis.x);
  v = DVec3(b, sign + axis.y * axis.y * a, -axis.y);
}

ConeRay cone_ray(const ConeSpec& cone, glm::dvec2 q) {
  DVec3 u, v;
  cone_basis(cone.axis, u, v);
  const DVec3 w = q.x * u + q.y * v;
  return {cone.apex + cone.start_radius * w, cone.axis + cone.tan_half_angle * w};
}

ConeCoverage polygon_coverage_and_depth(const ConeSpec& cone, std::span<const DVec3> vertices,
                                        double t_min, double t_max) {
  ConeCoverage out;
  if (vertices.size() < 3) return out;
  DVec3 u, v;
  cone_basis(cone.axis, u, v);
  // The polygon in the cone's basis about the apex: (x, y) across, t along the axis.
  std::vector<DVec3> polygon, scratch;
  polygon.reserve(vertices.size() + 8);
  double extent = 0.0;
  for (const DVec3& p : vertices) {
    const DVec3 d = p - cone.apex;
    polygon.emplace_back(glm::dot(d, u), glm::dot(d, v), glm::dot(d, cone.axis));
    extent = std::max({extent, std::fabs(polygon.back().x), std::fabs(polygon.back().y),
                       std::fabs(polygon.back().z)});
  }
  // The polygon's plane, dot(normal, p) = offset, before clipping can drop vertices.
  const DVec3 area_normal = newell_normal(polygon);
  const double area_normal_length = glm::length(area_normal);
  if (!(area_normal_length > 0.0)) return out;  // no area
  const DVec3 normal = area_normal / area_normal_length;
  DVec3 centroid(0.0);
  for (const DVec3& p : polygon) centroid += p;
  const double offset = glm::dot(normal, centroid / double(polygon.size()));

  const double tan = cone.tan_half_angle, start = cone.start_radius;
  const double s0 = virtual_apex_distance(cone);
  const bool central = std::isfinite(s0);

  // The range, clipped before anything else: t >= t_min and t <= t_max.
  if (t_min > 0.0) clip(polygon, scratch, {0.0, 0.0, 1.0, -t_min});
  if (t_max < std::numeric_limits<double>::infinity()) clip(polygon, scratch, {0.0, 0.0, -1.0, t_max});
  if (polygon.size() < 3) return out;

  if (!central && !(start > 0.0)) {
    // A ray: whether the axis meets the polygon at t >= 0, and where.
    clip(polygon, scratch, {0.0, 0.0, 1.0, 0.0});
    std::vector<glm::dvec2> flat;
    for (const DVec3& p : polygon) flat.emplace_back(p.x, p.y);
    if (flat.size() >= 3 && normal.z != 0.0 && polygon_contains(flat, glm::dvec2(0.0))) {
      out.fraction = 1.0;
      out.depth = std::max(offset / normal.z, 0.0);
    }
    return out;
  }

  // Keep t >= 0 (and for a pointed cone t >= a sliver of the extent, so that the projection's
  // division stays away from 0), and the square pyramid |x|, |y| <= 2 radius_at(t) around the
  // cone: it holds every cross-section, so the area within the disc is unchanged, and the
  // projected coordinates stay below twice the disc's radius however far out the polygon
  // reaches, which keeps the crossings with the circle precise.
  const double t_near = central ? std::max(0.0, kConeNearPlane * extent - s0) : 0.0;
  clip(polygon, scratch, {0.0, 0.0, 1.0, -t_near});
  clip(polygon, scratch, {-1.0, 0.0, 2.0 * tan, 2.0 * start});
  clip(polygon, scratch, {1.0, 0.0, 2.0 * tan, 2.0 * start});
  clip(polygon, scratch, {0.0, -1.0, 2.0 * tan, 2.0 * start});
  clip(polygon, scratch, {0.0, 1.0, 2.0 * tan, 2.0 * start});
  if (polygon.size() < 3) return out;

  // Central projection from the virtual apex onto a plane across the axis, or orthographic
  // along the axis for a cylinder. The plane lies at the apex (disc radius start) when the cone
  // has a start radius, which keeps the coordinates at the scale of the cone's own size
  // however small tan is, else at unit distance (disc radius tan).
  const double plane = s0 > 0.0 ? s0 : 1.0;
  std::vector<glm::dvec2> flat;
  flat.reserve(polygon.size());
  for (const DVec3& p : polygon) {
    const double scale = central ? plane / (p.z + s0) : 1.0;
    flat.emplace_back(p.x * scale, p.y * scale);
  }
  const double radius = central ? tan * plane : start;
  const double disc = std::numbers::pi * radius * radius;
  out.fraction = std::clamp(polygon_disc_area(flat, glm::dvec2(0.0), radius) / disc, 0.0, 1.0);
  if (out.fraction == 0.0) return out;

  // The depth: at the point p of the projection plane the polygon's plane lies at axial
  // distance t(p) = (offset - s0 n_xy . p / plane) / (n_z + n_xy . p / plane) from the apex
  // under the central projection (written so that no large s0 cancels), and at
  // (offset - n_xy . p) / n_z along the axis. The distance from the virtual apex falls as
  // sign(offset about it) n_xy . p grows under the central projection, and t falls as
  // sign(n_z) n_xy . p grows along the axis: the nearest point is where a linear function
  // of p is least.
  const glm::dvec2 n_xy(normal.x, normal.y);
  const double facing = central ? offset + normal.z * s0 : normal.z;
  if (facing == 0.0) return out;  // the plane holds the virtual apex or the axis' direction
  const auto nearest =
      polygon_disc_argmin_linear(flat, glm::dvec2(0.0), radius, -n_xy * std::copysign(1.0, facing));
  if (!nearest) return out;
  const double along = glm::dot(n_xy, *nearest);
  const double t = central ? (offset - s0 * along / plane) / (normal.z + along / plane)
                           : (offset - along) / normal.z;
  out.depth = std::max(t, 0.0);
  return out;
}

double sphere_coverage(const ConeSpec& cone, const DVec3& centre, double radius) {
  if (!(radius > 0.0)) return 0.0;
  const DVec3 d = centre - cone.apex;
  const double along = glm::dot(d, cone.axis);
  const double across = glm::length(d - along * cone.axis);
  if (along < -radius) return 0.0;  // wholly behind the start
  const double tan = cone.tan_half_angle, start = cone.start_radius;
  const double s0 = virtual_apex_distance(cone);
  if (std::isfinite(s0)) {
    const double s = along + s0;  // the centre's axial distance from the virtual apex
    const double distance = std::hypot(s, across);
    if (distance <= radius) return 1.0;  // the ball holds the virtual apex
    if (s <= 0.0) return 0.0;            // the rule's tan(beta) is undefined
    const double tan_alpha = radius / (std::sqrt(distance - radius) * std::sqrt(distance + radius));
    // The rule's discs in the plane through the centre (tan times s; s tan_beta = across),
    // which keeps their sizes at the scene's scale however small tan is.
    const double area = circle_overlap_area(tan_alpha * s, tan * s, across);
    return std::clamp(area / (std::numbers::pi * (tan * s) * (tan * s)), 0.0, 1.0);
  }
  // Along the axis: where the centre lies behind the start, only the ball's part at t >= 0
  // meets the rays, and its outline seen along the axis is the cross-section at t = 0.
  const double r = along >= 0.0 ? radius : std::sqrt((radius + along) * (radius - along));
  if (!(start > 0.0)) return across < r ? 1.0 : 0.0;  // a ray
  const double area = circle_overlap_area(r, start, across);
  return std::clamp(area / (std::numbers::pi * start * start), 0.0, 1.0);
}

glm::dvec2 nff_cone_sample(int i, int n) {
  const double golden_angle = std::numbers::pi * (3.0 - std::sqrt(5.0));
  const double r = std::sqrt((i + 0.5) / n);
  const double phi = golden_angle * i;
  return {r * std::cos(phi), r * std::sin(phi)};
}

ConeCoverage nff_cone_coverage_and_depth(const ConeSpec& cone, const ConeFrame& frame,
                                         int samples) {
  ConeCoverage out;
  if (samples <= 0) return out;
  int hits = 0;
  for (int i = 0; i < samples; ++i) {
    const ConeRay r = cone_ray(cone, nff_cone_sample(i, samples));
    const PreparedRay ray(Ray{Vec3(r.org), 0.0f, Vec3(r.dir), kInf});
    float t = 0.0f;
    if (intersect_cone(frame, ray, 0.0f, kInf, t)) {
      ++hits;
      out.depth = std::min(out.depth, double(t));  // dir's axial component is 1
    }
  }
  out.fraction = double(hits) / samples;
  return out;
}

}  // namespace cb
