// The cone query of the strategy interface (Amanatides, "Ray tracing with cones", 1984): a
// cone and an axial range in, every primitive whose surface the cone meets there out, each
// with its coverage of the cone's cross-section and its depth, nearest first. Which primitives
// a cone meets, and their coverage, are decided here, per primitive and in double, from the
// primitive alone; a strategy only culls the candidates it hands over, so every strategy that
// culls conservatively returns brute force's answer exactly. docs/cone-tracing.md says where
// the answer is approximate.
#pragma once

#include <cstdint>
#include <limits>
#include <optional>

#include "scene/cone_coverage.hpp"

namespace cb {

class PrimitiveSet;

// A cone on the axial range [tmin, tmax] (distances along its unit axis from the apex).
struct ConeQuery {
  ConeSpec cone;
  double tmin = 0.0;
  double tmax = std::numeric_limits<double>::infinity();
};

// A cone of half angle `degrees` in [0, 90) from apex along axis (any length > 0); throws
// UsageError naming the value otherwise (90° and beyond is no cone: its cross-section is
// unbounded).
ConeQuery cone_from_angle(const DVec3& apex, const DVec3& axis, double degrees,
                          double start_radius = 0.0);

// The query with its axis made unit, or UsageError (one line, naming the value) for a NaN or
// infinite apex, a zero axis, a negative or too wide spread, a negative start radius, tmin < 0
// or a NaN / empty-by-NaN range. tmin > tmax is allowed and meets nothing.
ConeQuery checked_cone(const ConeQuery& query);

// One primitive the cone meets: its coverage (the fraction of the cone's rays that meet it on
// the range, by the rules of scene/cone_coverage.hpp) and its depth (the axial distance of its
// nearest point inside the cone on the range).
struct ConeFragment {
  uint32_t prim = 0;
  double fraction = 0.0;
  double depth = 0.0;
  bool operator==(const ConeFragment&) const = default;
};

// The order of a query's answer: nearer first, the lower id on equal depths.
inline bool nearer_fragment(const ConeFragment& a, const ConeFragment& b) {
  return a.depth < b.depth || (a.depth == b.depth && a.prim < b.prim);
}

// The cone's solid on the range, seen in a half plane through its axis: the points (t, s) with
// tmin <= t <= t_end and 0 <= s <= start_radius + t tan. A ball meets the solid exactly when
// its disc in the half plane through its centre meets this trapezoid (the solid is a body of
// revolution), which gives the exact ball tests of the queries.
struct ConeProfile {
  double t0 = 0.0, t1 = 0.0;  // the range, t1 finite
  double r0 = 0.0, k = 0.0;   // radius r0 + k t

  // The distance from (t, s), s >= 0, to the trapezoid (0 inside it).
  double distance(double t, double s) const;
  // The least t of the trapezoid within `rho` of (t, s), or nothing when none is.
  std::optional<double> nearest_t(double t, double s, double rho) const;
};

// Whether a ball may meet the cone's solid on the range: the exact test with a relative slack
// of 1e-9 against rounding, so that it never rejects a ball that meets the solid (the
// strategies' culling tests and the polygons' triangle by triangle test).
bool cone_may_meet_ball(const ConeQuery& query, const DVec3& centre, double radius);

// Coverage at or below this is rounding, not area: the exact polygon coverage of a polygon that
// only touches the cone (at a vertex, along an edge, edge-on) comes out of the clip and the
// area sums as a few ulps of the disc, never near 1e-12 (the clipped coordinates stay within
// twice the disc's radius).
inline constexpr double kConeNoCoverage = 1e-12;

// The fragment of primitive `id`, or false when the cone does not meet it on the query's
// range. The query must be checked (checked_cone). Polygons and triangles meet it when their
// coverage on the range exceeds kConeNoCoverage (exact up to it); spheres when the ball's visible surface meets the
// solid (exact; a one-sided ball seen from inside only when its inside is visible), with the
// disc rule's coverage (which may then be 0 for a ball far off the axis); NFF cones when one of the sampled rays hits them on the range.
bool cone_fragment(const PrimitiveSet& prims, uint32_t id, const ConeQuery& query,
                   ConeFragment& out);

}  // namespace cb
