// The surface area of a primitive, and of its part inside an axis-aligned box: what the
// end-point overlap of a hierarchy (accel/bvh/quality.hpp) sums. Triangles and polygons are
// clipped exactly (in double). A sphere is cut into kSphereRows rows of equal height (so of
// equal area), each clipped exactly by the box's z planes and taken as its middle circle, whose
// part inside the box's x and y range is exact: the error is that of the row's curvature, well
// under a per cent. An NFF cone is cut into kSurfaceRows x kSurfaceSectors cells counted in or
// out by their centres, so each face that cuts it errs by about a row or a sector along its
// cut (about a per cent of the part it cuts; the tests bound both).
#pragma once

#include <cstdint>

#include "core/bounds.hpp"
#include "scene/primitive_set.hpp"

namespace cb {

inline constexpr int kSphereRows = 256;
inline constexpr int kSurfaceRows = 64, kSurfaceSectors = 128;

double triangle_area(const Vec3& v0, const Vec3& v1, const Vec3& v2);
// The area of the triangle's part inside the closed box.
double triangle_area_in_box(const Vec3& v0, const Vec3& v1, const Vec3& v2, const Box3& box);

double surface_area(const PrimitiveSet& prims, uint32_t id);
double area_in_box(const PrimitiveSet& prims, uint32_t id, const Box3& box);

}  // namespace cb
