// Triangles copied into leaf order beside the wide BVH's primitive ids, so that a leaf's
// triangles are tested from one contiguous array instead of through the PrimitiveSet's id →
// type → per-type array indirection (two dependent loads per test). The copy is the very data
// the PrimitiveSet tests (degenerate triangles already collapsed to a point), and the tests are
// PrimitiveSet::intersect (below) and occludes (occludes_counted_triangle) for a triangle,
// counter for counter, so hits and counts do not change.
#pragma once

#include <cstdint>
#include <vector>

#include "bvh/leaf_items.hpp"
#include "core/stats.hpp"
#include "scene/primitive_set.hpp"

namespace cb {

struct LeafTriangle {
  Vec3 v0, v1, v2;
  Side side;
  bool is_triangle;  // false: another primitive type, or a split polygon's triangle (LeafItems)
};
static_assert(sizeof(LeafTriangle) == 40);

inline std::vector<LeafTriangle> leaf_triangles(const PrimitiveSet& prims,
                                                const std::vector<uint32_t>& leaf_order) {
  std::vector<LeafTriangle> out(leaf_order.size());
  for (std::size_t i = 0; i < leaf_order.size(); ++i) {
    const uint32_t id = leaf_order[i];
    if (LeafItems::is_triangle_of(id) || prims.type(id) != PrimType::triangle) continue;
    const PrimitiveSet::TriangleData& t = prims.triangle(id);
    out[i] = {t.v0, t.v1, t.v2, t.side, true};
  }
  return out;
}

// PrimitiveSet::intersect for triangle `id` (closest-hit step, ties to the lower id); `t` is a
// LeafTriangle or anything with its fields (and maybe the kernel's first half, `edges`).
template <class Triangle, class Stats>
inline bool intersect_leaf_triangle(const Triangle& t, uint32_t id, const PreparedRay& r,
                                    Hit& best, Stats& stats) {
  if constexpr (Stats::counting) stats.add(Counter::prim_triangle);
  TriangleHit th;
  if (!intersect_triangle(t, r, r.tmin, best.t, th)) return false;
  if constexpr (Stats::counting) stats.add(Counter::hit_triangle);
  if (!closer(th.t, id, best)) return false;
  best.t = th.t, best.prim = id, best.u = th.u, best.v = th.v, best.sub = 0;
  return true;
}

}  // namespace cb
