#include "scene/disc_area.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace cb {

namespace {

// 2 x - sin(2 x) over 2: the area of a circular segment of half-angle x on a unit circle.
// For small x the difference cancels, so a Taylor series of 2x - sin 2x takes over there.
double segment_area_unit(double half_angle) {
  const double u = 2.0 * half_angle;
  if (u < 1e-2) {
    const double u2 = u * u;
    // u^3/6 - u^5/120 + u^7/5040 - u^9/362880: the next term is below 1e-22 relative.
    return 0.5 * u * u2 * (1.0 / 6.0 - u2 * (1.0 / 120.0 - u2 * (1.0 / 5040.0 - u2 / 362880.0)));
  }
  return 0.5 * (u - std::sin(u));
}

double cross(glm::dvec2 a, glm::dvec2 b) { return a.x * b.y - a.y * b.x; }

// The parameters t0 <= t1 in [0, 1] of the part of segment a + t e (t in [0, 1]) inside the
// circle of radius r about the origin; false when no part of positive length is inside.
bool segment_inside_circle(glm::dvec2 a, glm::dvec2 e, double r, double& t0, double& t1) {
  const double ee = glm::dot(e, e);
  if (ee == 0.0) return false;
  // |a + t e|^2 = r^2: the discriminant in the form ee r^2 - (a x e)^2, which keeps its
  // precision where the line passes near the circle (b^2 - ac would cancel there).
  const double ae = glm::dot(a, e);
  const double perp = cross(a, e);
  const double disc = ee * r * r - perp * perp;
  if (disc <= 0.0) return false;  // the line misses the disc or touches it
  const double root = std::sqrt(disc);
  t0 = std::clamp((-ae - root) / ee, 0.0, 1.0);
  t1 = std::clamp((-ae + root) / ee, 0.0, 1.0);
  return t0 < t1;  // else the crossings lie beyond the segment's ends
}

// Signed area of triangle (origin, a, b) intersected with the disc of radius r at the origin:
// positive when a -> b turns counter-clockwise about the origin. The segment splits at its
// crossings with the circle into parts outside (a sector of the swept angle) and at most one
// part inside (a triangle).
double signed_origin_triangle_disc_area(glm::dvec2 a, glm::dvec2 b, double r) {
  const glm::dvec2 e = b - a;
  const auto sector = [r](glm::dvec2 p, glm::dvec2 q) {
    return 0.5 * r * r * std::atan2(cross(p, q), glm::dot(p, q));
  };
  double t0 = 0.0, t1 = 0.0;
  if (!segment_inside_circle(a, e, r, t0, t1)) return sector(a, b);
  const glm::dvec2 p0 = t0 == 0.0 ? a : a + t0 * e;
  const glm::dvec2 p1 = t1 == 1.0 ? b : a + t1 * e;
  double area = 0.5 * cross(p0, p1);
  if (t0 > 0.0) area += sector(a, p0);
  if (t1 < 1.0) area += sector(p1, b);
  return area;
}

}  // namespace

double circle_overlap_area(double r1, double r2, double d) {
  r1 = std::max(r1, 0.0);
  r2 = std::max(r2, 0.0);
  d = std::fabs(d);
  if (r1 == 0.0 || r2 == 0.0 || d >= r1 + r2) return 0.0;
  const double small = std::min(r1, r2);
  if (d <= std::fabs(r1 - r2)) return std::numbers::pi * small * small;
  // The common chord: its half-length h (a product form of Heron's formula, each factor
  // positive here, square roots taken pairwise and d divided out early so that a tiny d
  // underflows neither the product nor d squared) and its distances x1, x2 from the two
  // centres (negative when a centre lies beyond the chord). The segments' half-angles follow
  // from atan2.
  const double diff = r1 - r2;
  const double outer = std::sqrt(std::max((r1 + r2 + d) * (r1 + r2 - d), 0.0));
  const double inner = std::sqrt(std::max(d + diff, 0.0)) * std::sqrt(std::max(d - diff, 0.0));
  const double h = 0.5 * outer * (inner / d);
  const double x1 = 0.5 * (d + (diff / d) * (r1 + r2));
  const double x2 = 0.5 * (d - (diff / d) * (r1 + r2));
  const double area = r1 * r1 * segment_area_unit(std::atan2(h, x1)) +
                      r2 * r2 * segment_area_unit(std::atan2(h, x2));
  return std::clamp(area, 0.0, std::numbers::pi * small * small);
}

double polygon_disc_area(std::span<const glm::dvec2> polygon, glm::dvec2 centre, double radius) {
  const size_t n = polygon.size();
  if (n < 3 || !(radius > 0.0)) return 0.0;
  double sum = 0.0;
  for (size_t i = 0; i < n; ++i) {
    const glm::dvec2 a = polygon[i] - centre, b = polygon[(i + 1) % n] - centre;
    sum += signed_origin_triangle_disc_area(a, b, radius);
  }
  return std::min(std::fabs(sum), std::numbers::pi * radius * radius);
}

std::optional<glm::dvec2> polygon_disc_argmin_linear(std::span<const glm::dvec2> polygon,
                                                     glm::dvec2 centre, double radius,
                                                     glm::dvec2 gradient) {
  const size_t n = polygon.size();
  std::optional<glm::dvec2> best;
  if (n < 3 || !(radius > 0.0)) return best;
  double least = std::numeric_limits<double>::infinity();
  const auto consider = [&](glm::dvec2 p) {
    const double value = glm::dot(gradient, p);
    if (!best || value < least) {
      best = p;
      least = value;
    }
  };
  for (size_t i = 0; i < n; ++i) {
    const glm::dvec2 a = polygon[i] - centre, e = polygon[(i + 1) % n] - polygon[i];
    double t0 = 0.0, t1 = 0.0;
    if (!segment_inside_circle(a, e, radius, t0, t1)) continue;
    consider(centre + a + t0 * e);  // a vertex inside, or where the edge enters the disc
    consider(centre + a + t1 * e);
  }
  const double g = glm::length(gradient);
  if (g > 0.0) {
    const glm::dvec2 lowest = centre - gradient * (radius / g);
    if (polygon_contains(polygon, lowest)) consider(lowest);
  } else if (!best && polygon_contains(polygon, centre)) {
    best = centre;  // a polygon enclosing the disc: any point will do for a constant function
  }
  return best;
}

bool polygon_contains(std::span<const glm::dvec2> polygon, glm::dvec2 point) {
  const size_t n = polygon.size();
  int winding = 0;
  for (size_t i = 0; i < n; ++i) {
    const glm::dvec2 a = polygon[i] - point, b = polygon[(i + 1) % n] - point;
    if (a.y <= 0.0) {
      if (b.y > 0.0 && cross(a, b) > 0.0) ++winding;  // an upward crossing right of the point
    } else if (b.y <= 0.0 && cross(a, b) < 0.0) {
      --winding;  // a downward crossing right of the point
    }
  }
  return winding != 0;
}

}  // namespace cb
