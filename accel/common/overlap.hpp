// Conservative primitive/box overlap for the space-dividing strategies: a primitive is put in
// every cell it touches and (for the exact tests) in few others. Boxes are padded by a margin
// that dominates the rounding of traversal and kernels, so no cell a hit can lie in is dropped.
#pragma once

#include <cstdint>
#include <string>

#include "core/bounds.hpp"
#include "scene/primitive_set.hpp"

namespace cb {

enum class Assign : uint8_t { exact, bbox };
Assign parse_assign(const std::string& s);  // "exact" | "bbox"

// The padding of every cell / node box of a structure over `world`: kPadUlps float ulps of the
// world's largest coordinate magnitude. Plane distances, the DDA and the exact kernels err by a
// few ulps of |origin| + |point|, so this covers rays starting up to tens of scene sizes away.
inline constexpr float kPadUlps = 256.0f;
float overlap_pad(const Box3& world);
Box3 padded(const Box3& b, float pad);

bool box_box_overlap(const Box3& a, const Box3& b);
// Separating-axis test (Akenine-Möller 2001), in double: the 13 axes are exact for triangles.
bool triangle_box_overlap(const Vec3& v0, const Vec3& v1, const Vec3& v2, const Box3& box);
// The sphere's surface (not the ball) meets the box: min distance <= r <= max distance (Arvo).
bool sphere_box_overlap(const Vec3& center, float radius, const Box3& box);
// NFF's open cone: separating axes on the solid frustum (exact support function of the two end
// discs) plus rejection of boxes strictly inside the solid; conservative, tighter than the box.
bool cone_box_overlap(const ConeFrame& cone, const Box3& box);

// Primitive `id` against an already padded box, exactly or by its (padded) bounding box.
bool prim_box_overlap(const PrimitiveSet& prims, uint32_t id, const Box3& padded_box, Assign mode,
                      float pad);

}  // namespace cb
