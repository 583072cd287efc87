// A small BVH over the triangles of one large polygon (the gear faces have 142), so that the
// exact ray/polygon test costs a few box tests and triangles instead of all of them. Boxes use
// the conservative slab test, so no triangle the ray hits is ever culled: the test's answer is
// exactly that of testing every triangle.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "core/bounds.hpp"
#include "scene/primitives.hpp"

namespace cb {

struct TriangleData {
  Vec3 v0, v1, v2;
  Side side;
};

struct PolyNode {
  Box3 box;
  uint32_t offset;  // interior: right child (left = this + 1); leaf: first triangle
  uint32_t count;   // 0: interior
};

// Polygons with more triangles than this get a BVH; smaller ones are tested linearly.
inline constexpr uint32_t kPolygonBvhMinTriangles = 8;

// Reorders `tris` into leaf order and returns the depth-first nodes (leaves of <= 2 triangles,
// object-median splits, so depth <= log2(n)).
std::vector<PolyNode> build_polygon_bvh(std::span<TriangleData> tris);

}  // namespace cb
