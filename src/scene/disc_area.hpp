// Exact areas of plane figures intersected with a disc: two discs (the lens), and a simple
// polygon with a disc. Cone tracing measures how much of a cone's circular cross-section a
// primitive covers with these (scene/cone_coverage.hpp). Everything is in double.
#pragma once

#include <glm/glm.hpp>

#include <optional>
#include <span>

namespace cb {

// Area of the intersection of two discs of radii r1, r2 (negative radii count as 0) whose
// centres are d apart (|d| is used). Disjoint or tangent discs give 0, a disc inside the other
// the smaller disc's area. The lens is the sum of two circular segments, each computed from
// its half-angle with a series where the closed form would cancel, so that the area keeps its
// relative precision near tangency; d = 0 and distances that round just outside
// [|r1 - r2|, r1 + r2] give no NaN.
double circle_overlap_area(double r1, double r2, double d);

// Area of a simple polygon (either orientation, convex or not; repeated vertices and
// zero-length edges allowed) intersected with the disc of the given centre and radius: the
// absolute value of the sum over edges of the signed area of triangle (centre, edge) ∩ disc,
// each a sum of triangle pieces (the edge's part inside the circle) and circular-sector pieces
// (its parts outside). Fewer than three vertices or a radius <= 0 give 0.
double polygon_disc_area(std::span<const glm::dvec2> polygon, glm::dvec2 centre, double radius);

// The point p of the polygon ∩ disc (the polygon as in polygon_disc_area) where dot(gradient, p)
// is least, or none when they do not meet. A linear function takes its minimum over that set at
// a polygon vertex inside the disc, at a crossing of an edge with the circle, or at the circle's
// point furthest along -gradient when the polygon contains it; this compares those.
std::optional<glm::dvec2> polygon_disc_argmin_linear(std::span<const glm::dvec2> polygon,
                                                     glm::dvec2 centre, double radius,
                                                     glm::dvec2 gradient);

// Whether the point lies inside the polygon by the non-zero winding rule (a simple polygon
// of either orientation: inside it). A point on the boundary may go either way.
bool polygon_contains(std::span<const glm::dvec2> polygon, glm::dvec2 point);

}  // namespace cb
