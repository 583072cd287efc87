// A laid-out leaf's tests (bvh/wide/leaf_blocks.hpp): from its SIMD blocks where it has them,
// otherwise the scalar loop over its triangle copies, or by id. Shared by the wide BVH and the
// kd-tree, so that a leaf's tests and counts are the same code in both. A tree with a mailbox
// passes it as `skip`: an item it has tested already is counted as a mailbox skip instead of a
// test, in leaf order, as the scalar loop of accel/common/leaf_intersect.hpp counts it.
#pragma once

#include <algorithm>
#include <bit>
#include <cstdint>

#include "accel/bvh/leaf_items.hpp"
#include "accel/bvh/wide/leaf_blocks.hpp"
#include "accel/bvh/wide/leaf_cones.hpp"
#include "accel/bvh/wide/leaf_spheres.hpp"
#include "accel/bvh/wide/leaf_triangles.hpp"
#include "accel/common/mailbox.hpp"

namespace cb {

// No mailbox: nothing is skipped, and the skip code compiles away.
struct NoLeafSkip {
  static constexpr bool enabled = false;
  bool operator()(uint32_t) const { return false; }
};

// A per-ray mailbox over plain primitive ids (a tree without split-polygon references).
template <class Mailbox>
struct MailboxSkip {
  static constexpr bool enabled = Mailbox::enabled;
  Mailbox& mailbox;
  bool operator()(uint32_t id) const { return mailbox.seen(id); }
};

// V4: the 4-lane set of the blocks' pass.
template <class V4>
class LeafTests {
 public:
  using D4 = DoubleLanesOf<V4>;  // the lanes of the cone pass

  // refs: the laid-out references; blocks and block_slots: LeafBlocks'; scalar: the copies of
  // refs[block_slots, end), or null to test those by id.
  LeafTests(const PrimitiveSet& prims, const LeafItems& items, const uint32_t* refs,
            const TriangleBlock* blocks, uint32_t block_slots, const LeafTriangle* scalar)
      : prims_(prims), items_(items), refs_(refs), blocks_(blocks), block_slots_(block_slots),
        scalar_(scalar) {}

  // The leaf's tests (its visit is the caller's to count): true when occluded (Any), `found`
  // when a closer hit was found.
  template <bool Any, class Stats, class Skip = NoLeafSkip>
  [[gnu::always_inline]] bool leaf(uint32_t first, uint32_t count, const PreparedRay& r,
                                   const LeafRay<V4>& lr, Hit& best, Stats& stats, bool& found,
                                   Skip skip = {}) const {
    if (first < block_slots_) return block_leaf<Any>(first, count, r, lr, best, stats, found, skip);
    const LeafTriangle* tris = scalar_ ? scalar_ + (first - block_slots_) : nullptr;
    for (uint32_t i = 0; i < count; ++i) {
      const uint32_t ref = refs_[first + i];
      if constexpr (Skip::enabled) {
        if (skip(ref)) {
          if constexpr (Stats::counting) stats.add(Counter::mailbox_skip);
          continue;
        }
      }
      if (tris && tris[i].is_triangle) {
        if constexpr (Any) {
          if (occludes_counted_triangle(tris[i], r, stats)) return true;
        } else {
          found |= intersect_leaf_triangle(tris[i], ref, r, best, stats);
        }
        continue;
      }
      if (tris && tris[i].is_sphere) {
        const SphereDisc s = sphere_disc(tris[i].v0, tris[i].v1.x, r);
        if constexpr (Any) {
          if (occludes_leaf_sphere(s, tris[i].side, r, stats)) return true;
        } else {
          found |= intersect_leaf_sphere(s, tris[i].side, ref, r, best, stats);
        }
        continue;
      }
      if (item<Any>(ref, r, best, stats, found)) return true;
    }
    return false;
  }

  // One leaf item that is not tested from a triangle copy: through LeafItems (by id).
  template <bool Any, class Stats>
  bool item(uint32_t ref, const PreparedRay& r, Hit& best, Stats& stats, bool& found) const {
    if constexpr (Any) {
      return items_.occludes(prims_, ref, r, stats);
    } else {
      found |= items_.intersect(prims_, ref, r, best, stats);
      return false;
    }
  }

  // The leaf from its blocks: the scalar loop above, item for item, except that the triangles,
  // spheres and cones the SIMD passes reject are only counted (see bvh/wide/leaf_blocks.hpp for
  // why that is exact).
  template <bool Any, class Stats, class Skip = NoLeafSkip>
  bool block_leaf(uint32_t first, uint32_t count, const PreparedRay& r, const LeafRay<V4>& lr,
                  Hit& best, Stats& stats, bool& found, Skip skip = {}) const {
    for (uint32_t p = first, end = first + count; p < end;) {
      const uint32_t lo = p % kLeafBlock, hi = std::min(kLeafBlock, lo + (end - p));
      const uint32_t base = p - lo;
      p += hi - lo;
      const TriangleBlock& block = blocks_[base / kLeafBlock];
      const uint32_t valid = ((1u << hi) - 1) & ~((1u << lo) - 1);
      // The items the mailbox has seen (first lanes only): counted as skips in leaf order, and
      // left out of the passes.
      uint32_t skipped = 0;
      if constexpr (Skip::enabled) {
        for (uint32_t m = valid & block.item_mask; m; m &= m - 1) {
          const uint32_t i = uint32_t(__builtin_ctz(m));
          if (skip(refs_[base + i])) skipped |= 1u << i;
        }
      }
      const uint32_t live = valid & ~(skipped | (skipped & block.quad_mask) << 1);
      const uint32_t tri = block.triangle_mask & live, sph = block.sphere_mask & live;
      const uint32_t filtered = block.pass_mask() & live;
      uint32_t missed = 0;  // item lanes
      LaneEdges edges;  // filled only when a triangle lane needs the scalar second half
      if (filtered) {
        const BlockEdges<V4> e(block, lr);
        missed = e.misses(block, r, filtered);
        if (tri & ~missed) edges.store(e);
        // A quad is a miss when both its lanes are; it is then its first lane.
        const uint32_t quads = block.quad_mask;
        missed = (missed & ~(quads | quads << 1)) | (quads & missed & missed >> 1);
      }
      // The sphere pass only where it tests two or more spheres at once: a lone sphere runs the
      // scalar first half (the same kernel) instead, without the lane stores.
      const bool sphere_pass = std::popcount(sph) >= 2;
      LaneSpheres spheres;  // filled only when a sphere lane needs the scalar second half
      if (sphere_pass) {
        const BlockSpheres<V4> s(block, r, lr);
        const uint32_t sphere_missed = s.certain_misses() & sph;
        if (sph & ~sphere_missed) spheres.store(s);
        missed |= sphere_missed;
      }
      // The cone pass likewise, in double over 4 lanes (bvh/wide/leaf_cones.hpp).
      const uint32_t con = block.cone_mask & live;
      const bool cone_pass = std::popcount(con) >= 2;
      LaneCones cones;  // filled only when a cone lane needs the scalar second half
      if (cone_pass) {
        const BlockCones<D4> c(block, r);
        const uint32_t cone_missed = c.certain_misses() & con;
        if (con & ~cone_missed) cones.store(c);
        missed |= cone_missed;
      }
      uint32_t todo = live & block.item_mask & ~missed;
      while (todo) {
        const uint32_t i = uint32_t(__builtin_ctz(todo));
        todo &= todo - 1;
        if constexpr (Stats::counting) {
          // Rejected and skipped lanes before this one: counted now, so that an occluder stops
          // the count exactly where the scalar loop stops.
          const uint32_t before = (1u << i) - 1;
          count_misses(block, missed & before, stats);
          missed &= ~before;
          if constexpr (Skip::enabled) {
            stats.add(Counter::mailbox_skip, uint32_t(std::popcount(skipped & before)));
            skipped &= ~before;
          }
        }
        const uint32_t ref = refs_[base + i];
        if (tri >> i & 1) {
          const LeafTriangle l = block.lane(i);
          const LaneTriangle t{l.v0, l.v1, l.v2, l.side, l.is_polygon, edges.lane(i)};
          if constexpr (Any) {
            if (occludes_counted_triangle(t, r, stats)) return true;
          } else {
            found |= intersect_leaf_triangle(t, ref, r, best, stats);
          }
        } else if (sph >> i & 1) {
          const SphereDisc s = sphere_pass ? spheres.lane(i, lr.a)
                                           : sphere_disc(block.sphere_center(i),
                                                         block.sphere_radius(i), r);
          if constexpr (Any) {
            if (occludes_leaf_sphere(s, block.side[i], r, stats)) return true;
          } else {
            found |= intersect_leaf_sphere(s, block.side[i], ref, r, best, stats);
          }
        } else if (con >> i & 1) {
          const ConeFrame f = block.cone_frame(i);
          const ConeQuadratic q = cone_pass ? cones.lane(i) : cone_quadratic(f, r);
          if constexpr (Any) {
            if (occludes_leaf_cone(f, q, r, stats)) return true;
          } else {
            found |= intersect_leaf_cone(f, q, ref, r, best, stats);
          }
        } else if (item<Any>(ref, r, best, stats, found)) {
          return true;
        }
      }
      if constexpr (Stats::counting) {
        count_misses(block, missed, stats);
        if constexpr (Skip::enabled)
          stats.add(Counter::mailbox_skip, uint32_t(std::popcount(skipped)));
      }
    }
    return false;
  }

 private:
  // The tests of the block's `lanes` the pass rejected, counted as the kernel counts a miss.
  template <class Stats>
  static void count_misses(const TriangleBlock& block, uint32_t lanes, Stats& stats) {
    const uint32_t polygons = lanes & (block.polygon_mask | block.quad_mask);
    const uint32_t spheres = lanes & block.sphere_mask, cones = lanes & block.cone_mask;
    stats.add(Counter::prim_triangle,
              uint32_t(std::popcount(lanes & ~polygons & ~spheres & ~cones)));
    stats.add(Counter::prim_polygon, uint32_t(std::popcount(polygons)));
    stats.add(Counter::prim_sphere, uint32_t(std::popcount(spheres)));
    stats.add(Counter::prim_cone, uint32_t(std::popcount(cones)));
  }

  const PrimitiveSet& prims_;
  const LeafItems& items_;
  const uint32_t* refs_;
  const TriangleBlock* blocks_;
  uint32_t block_slots_;
  const LeafTriangle* scalar_;
};

}  // namespace cb
