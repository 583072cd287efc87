// What a BVH leaf refers to: a primitive by id (tested through the PrimitiveSet), or, with the
// top bit set, one triangle of a split polygon (scene/polygon_triangle.hpp), indexing a copy
// of those triangles laid out in leaf order. Binary and wide traversals test leaves through
// this one class, so both answer and count a split polygon alike.
#pragma once

#include <cstdint>
#include <vector>

#include "accel/bvh/build/build_tree.hpp"
#include "scene/polygon_triangle.hpp"
#include "scene/primitive_set.hpp"

namespace cb {

class LeafItems {
 public:
  static constexpr uint32_t kTriangleOf = 1u << 31;  // primitive ids stay below 2^30

  LeafItems() = default;
  // Rewrites `refs` (the leaves' item numbers, in leaf order) into references; copies the
  // split polygons' triangles in the order their leaves first refer to them.
  LeafItems(const PrimitiveSet& prims, const std::vector<BuildItem>& items,
            std::vector<uint32_t>& refs);

  static bool is_triangle_of(uint32_t ref) { return (ref & kTriangleOf) != 0; }
  const PolygonTriangle& triangle_of(uint32_t ref) const { return tris_[ref & ~kTriangleOf]; }
  // The primitive a reference belongs to (a split polygon's triangle: the polygon).
  uint32_t prim_of(uint32_t ref) const { return is_triangle_of(ref) ? triangle_of(ref).prim : ref; }
  std::size_t triangles() const { return tris_.size(); }
  std::size_t bytes() const { return tris_.size() * sizeof(PolygonTriangle); }

  template <class Stats>
  bool intersect(const PrimitiveSet& prims, uint32_t ref, const PreparedRay& r, Hit& best,
                 Stats& stats) const {
    if (is_triangle_of(ref)) return intersect_polygon_triangle(prims, triangle_of(ref), r, best, stats);
    return prims.intersect(ref, r, best, stats);
  }
  template <class Stats>
  bool occludes(const PrimitiveSet& prims, uint32_t ref, const PreparedRay& r,
                Stats& stats) const {
    if (is_triangle_of(ref)) return occludes_counted_triangle(triangle_of(ref), r, stats);
    return prims.occludes(ref, r, stats);
  }

 private:
  std::vector<PolygonTriangle> tris_;
};

}  // namespace cb
