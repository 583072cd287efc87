// A radiosity patch: a piece of one primitive's surface (a sub-triangle of a triangle or of a
// polygon's triangulation, a cell of a sphere or cone in its two surface parameters) or of an
// area light (a rectangle, disk or sphere cell), with the area-uniform point sampling that
// ray-cast form factors need. One patch shows one side of its surface: its normal points the
// way it emits and reflects.
#pragma once

#include <cstdint>

#include "core/math.hpp"
#include "core/ray.hpp"

namespace cb {

enum class PatchShape : uint8_t { triangle, parallelogram, sphere_cell, cone_cell, disk_cell };

// A point of a patch with the bound on its floating-point error (as SurfacePoint keeps it),
// and the patch's unit normal there.
struct PatchPoint {
  Vec3 p{0.0f}, err{0.0f}, n{0.0f, 0.0f, 1.0f};
};

struct Patch {
  PatchShape shape = PatchShape::triangle;
  uint32_t prim = kNoPrim;   // scene primitive, or kNoPrim for a piece of an area light
  uint32_t light = 0;        // the area light's index when prim == kNoPrim
  float sign = 1.0f;         // +1: the surface's front (outside), -1: its back (inside)
  // triangle: corners a, b, c (counter-clockwise seen from the front);
  // parallelogram: corner a, edges b and c (front toward b × c);
  // sphere_cell: centre a, radius r0, z (cosine of the polar angle) in [u0, u1], azimuth in
  //   [v0, v1] about world z;
  // cone_cell: base a, apex b, radii r0 (base) and r1 (apex), fraction of the height in
  //   [u0, u1], azimuth in [v0, v1] about the axis (frame x, y);
  // disk_cell: centre a, normal b, radius in [u0, u1], azimuth in [v0, v1] (frame x, y).
  Vec3 a{0.0f}, b{0.0f}, c{0.0f};
  Vec3 x{1.0f, 0.0f, 0.0f}, y{0.0f, 1.0f, 0.0f};
  float r0 = 0.0f, r1 = 0.0f;
  float u0 = 0.0f, u1 = 1.0f, v0 = 0.0f, v1 = 1.0f;
  float area = 0.0f;
  Vec3 centre{0.0f}, normal{0.0f, 0.0f, 1.0f};  // the patch's midpoint and its normal there
  Vec3 emission{0.0f};     // emitted radiance Le
  Vec3 reflectance{0.0f};  // diffuse reflectance ρ = kd·C (0 for light patches)

  // The point at `u` in [0, 1)², uniform over the patch's area.
  PatchPoint at(Vec2 u) const;
};

// Fills area, centre and normal from the shape's fields.
void finish_patch(Patch& p);

}  // namespace cb
