// Polygon triangulation by ear clipping, so that any planar polygon (convex or concave, such as
// the 144-vertex gear faces) is tested as a set of watertight triangles that keep its winding.
#pragma once

#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include "core/math.hpp"

namespace cb {

// Newell's normal: robust for concave and nearly degenerate polygons; its length is twice the
// polygon's area, its direction the counter-clockwise front.
DVec3 newell_normal(std::span<const Vec3> vertices);

// Triangles as index triples into `vertices`, counter-clockwise like the polygon. Returns an
// empty list when the polygon has no area (fewer than three non-collinear vertices).
std::vector<std::array<uint32_t, 3>> triangulate_polygon(std::span<const Vec3> vertices);

}  // namespace cb
