#include "scene/cone_query.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>

#include "core/error.hpp"
#include "scene/primitive_set.hpp"

namespace cb {

namespace {

bool finite(const DVec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

std::string text(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.9g", v);
  return buf;
}

using Point = glm::dvec2;  // (t, s) in the half plane

double segment_distance(Point p, Point a, Point b) {
  const Point ab = b - a;
  const double len2 = glm::dot(ab, ab);
  const double u = len2 > 0.0 ? std::clamp(glm::dot(p - a, ab) / len2, 0.0, 1.0) : 0.0;
  return glm::length(p - (a + u * ab));
}

// The trapezoid's corners, counter-clockwise from the near end of the axis.
std::array<Point, 4> corners(const ConeProfile& c) {
  return {Point{c.t0, 0.0}, Point{c.t1, 0.0}, Point{c.t1, c.r0 + c.k * c.t1},
          Point{c.t0, c.r0 + c.k * c.t0}};
}

bool inside(const ConeProfile& c, Point p) {
  return p.x >= c.t0 && p.x <= c.t1 && p.y >= 0.0 && p.y <= c.r0 + c.k * p.x;
}

// The sidedness rule for a polygon: its visible side faces the apex.
bool faces_apex(const DVec3& v0, const DVec3& v1, const DVec3& v2, Side side, const DVec3& apex) {
  if (side == Side::both) return true;
  const double f = glm::dot(glm::cross(v1 - v0, v2 - v0), apex - v0);
  return side == Side::front ? f > 0.0 : f < 0.0;
}

}  // namespace

bool cone_may_meet_ball(const ConeQuery& q, const DVec3& centre, double radius) {
  const DVec3 d = centre - q.cone.apex;
  const double along = glm::dot(d, q.cone.axis);
  const double across = glm::length(d - along * q.cone.axis);
  const ConeProfile profile{q.tmin, std::min(q.tmax, along + radius), q.cone.start_radius,
                            q.cone.tan_half_angle};
  if (!(profile.t1 >= profile.t0)) return false;
  const double slack = 1e-9 * (glm::length(d) + radius + profile.r0 + profile.k * profile.t1);
  return profile.distance(along, across) <= radius + slack;
}

namespace {

bool polygon_fragment(std::span<const PrimitiveSet::TriangleData> triangles,
                      const ConeQuery& q, ConeFragment& out) {
  double fraction = 0.0, depth = std::numeric_limits<double>::infinity();
  for (const PrimitiveSet::TriangleData& t : triangles) {
    const std::array<DVec3, 3> v{DVec3(t.v0), DVec3(t.v1), DVec3(t.v2)};
    // The exact coverage only for a triangle whose bounding ball meets the solid: the rest
    // cover nothing (a gear's 142 triangles, most far off the cone).
    const DVec3 centre = (v[0] + v[1] + v[2]) / 3.0;
    const double radius = std::max({glm::length(v[0] - centre), glm::length(v[1] - centre),
                                    glm::length(v[2] - centre)});
    if (!cone_may_meet_ball(q, centre, radius)) continue;
    if (!faces_apex(v[0], v[1], v[2], t.side, q.cone.apex)) continue;
    const ConeCoverage c = polygon_coverage_and_depth(q.cone, v, q.tmin, q.tmax);
    if (c.fraction > kConeNoCoverage) fraction += c.fraction, depth = std::min(depth, c.depth);
  }
  if (!(fraction > kConeNoCoverage) || !std::isfinite(depth)) return false;
  out.fraction = std::min(fraction, 1.0);
  out.depth = depth;
  return true;
}

bool sphere_fragment(const PrimitiveSet::SphereData& s, const ConeQuery& q, ConeFragment& out) {
  const DVec3 centre(s.center);
  const double radius = s.radius;
  const DVec3 d = centre - q.cone.apex;
  const double along = glm::dot(d, q.cone.axis);
  const double across = glm::length(d - along * q.cone.axis);
  const bool apex_inside = glm::length(d) < radius;
  // From inside, only a ball whose inside is visible is seen (everywhere); from outside, any.
  if (apex_inside && s.side == Side::front) return false;
  ConeProfile profile{q.tmin, std::min(q.tmax, along + radius), q.cone.start_radius,
                      q.cone.tan_half_angle};
  if (!(profile.t1 >= profile.t0)) return false;
  const std::optional<double> nearest = profile.nearest_t(along, across, radius);
  if (!nearest) return false;
  out.fraction = apex_inside ? 1.0 : sphere_coverage(q.cone, centre, radius);
  // A ball seen only from inside shows its far side: its depth is where the axis leaves it
  // (or the range ends first).
  if (apex_inside || s.side == Side::back) {
    const double half = std::sqrt(std::max(0.0, radius * radius - across * across));
    out.depth = std::clamp(along + half, *nearest, profile.t1);
  } else {
    out.depth = *nearest;
  }
  return true;
}

bool nff_cone_fragment(const ConeFrame& frame, const ConeQuery& q, ConeFragment& out) {
  const ConeCoverage c = nff_cone_coverage_and_depth(q.cone, frame);
  if (!(c.fraction > 0.0) || c.depth < q.tmin || c.depth > q.tmax) return false;
  out.fraction = c.fraction;
  out.depth = c.depth;
  return true;
}

}  // namespace

ConeQuery cone_from_angle(const DVec3& apex, const DVec3& axis, double degrees,
                          double start_radius) {
  if (!(degrees >= 0.0 && degrees < 90.0))
    throw UsageError("cone half angle " + text(degrees) + "° is not in [0, 90)");
  ConeQuery q;
  q.cone.apex = apex;
  q.cone.axis = axis;
  q.cone.tan_half_angle = degrees == 0.0 ? 0.0 : std::tan(degrees * std::numbers::pi / 180.0);
  q.cone.start_radius = start_radius;
  return checked_cone(q);
}

ConeQuery checked_cone(const ConeQuery& query) {
  ConeQuery q = query;
  if (!finite(q.cone.apex)) throw UsageError("cone query: the apex is not finite");
  const double len = glm::length(q.cone.axis);
  if (!finite(q.cone.axis) || !(len > 0.0) || !std::isfinite(len))
    throw UsageError("cone query: the axis is zero or not finite");
  q.cone.axis /= len;
  if (!(q.cone.tan_half_angle >= 0.0) || !std::isfinite(q.cone.tan_half_angle))
    throw UsageError("cone query: the spread (tan of the half angle " +
                     text(q.cone.tan_half_angle) + ") is negative, infinite or NaN");
  if (!(q.cone.start_radius >= 0.0) || !std::isfinite(q.cone.start_radius))
    throw UsageError("cone query: the start radius " + text(q.cone.start_radius) +
                     " is negative, infinite or NaN");
  if (!(q.tmin >= 0.0) || !std::isfinite(q.tmin) || std::isnan(q.tmax))
    throw UsageError("cone query: the range [" + text(q.tmin) + ", " + text(q.tmax) +
                     "] needs a finite tmin >= 0 and a tmax that is not NaN");
  return q;
}

double ConeProfile::distance(double t, double s) const {
  const Point p{t, s};
  if (inside(*this, p)) return 0.0;
  const std::array<Point, 4> c = corners(*this);
  double best = std::numeric_limits<double>::infinity();
  for (int i = 0; i < 4; ++i) best = std::min(best, segment_distance(p, c[i], c[(i + 1) % 4]));
  return best;
}

// The least t over the intersection of two convex sets, the disc and the trapezoid, lies at a
// corner of that intersection: a corner of the trapezoid inside the disc, the disc's leftmost
// point inside the trapezoid, or a crossing of the circle with an edge.
std::optional<double> ConeProfile::nearest_t(double t, double s, double rho) const {
  const Point centre{t, s};
  if (!(distance(t, s) <= rho)) return std::nullopt;
  double best = std::numeric_limits<double>::infinity();
  const std::array<Point, 4> c = corners(*this);
  for (const Point& p : c)
    if (glm::length(p - centre) <= rho) best = std::min(best, p.x);
  if (const Point left{t - rho, s}; inside(*this, left)) best = std::min(best, left.x);
  for (int i = 0; i < 4; ++i) {
    const Point a = c[i], ab = c[(i + 1) % 4] - a, f = a - centre;
    const double qa = glm::dot(ab, ab);
    if (!(qa > 0.0)) continue;
    const double qb = glm::dot(f, ab), qc = glm::dot(f, f) - rho * rho;
    const double disc = qb * qb - qa * qc;
    if (disc < 0.0) continue;
    const double root = std::sqrt(disc);
    for (const double u : {(-qb - root) / qa, (-qb + root) / qa})
      if (u >= 0.0 && u <= 1.0) best = std::min(best, a.x + u * ab.x);
  }
  // The distance test passed, so the sets meet; rounding may still have missed every corner
  // of a tangent contact, whose t is then the nearest point of the trapezoid to the centre.
  if (!std::isfinite(best)) best = std::clamp(t, t0, t1);
  return std::clamp(best, t0, t1);
}

bool cone_fragment(const PrimitiveSet& prims, uint32_t id, const ConeQuery& q, ConeFragment& out) {
  out.prim = id;
  if (q.tmin > q.tmax) return false;
  switch (prims.type(id)) {
    case PrimType::triangle: return polygon_fragment({&prims.triangle(id), 1}, q, out);
    case PrimType::polygon: return polygon_fragment(prims.polygon_triangles(id), q, out);
    case PrimType::sphere: return sphere_fragment(prims.sphere(id), q, out);
    case PrimType::cone: return nff_cone_fragment(prims.cone(id), q, out);
  }
  return false;
}

}  // namespace cb
