// Traversal of the W-wide BVH: one SIMD test of all children per node, hit children visited
// nearest first (sorted by entry distance, ties by slot), the interval shrinking with each hit.
#pragma once

#include <algorithm>
#include <bit>
#include <cstdint>

#include "accel/bvh/bvh_queries.hpp"
#include "accel/bvh/leaf_items.hpp"
#include "accel/bvh/wide/wide_bvh.hpp"
#include "accel/bvh/wide/packet.hpp"
#include "accel/bvh/wide/leaf_blocks.hpp"
#include "accel/bvh/wide/leaf_tests.hpp"
#include "accel/bvh/wide/child_boxes.hpp"
#include "accel/bvh/wide/packet_leaves.hpp"
#include "accel/common/memory_info.hpp"
#include "accel/strategy.hpp"

namespace cb {

// Where a leaf's triangles are tested from (the `leaf_triangles` parameter): through the
// PrimitiveSet by id, from a leaf-ordered copy (bvh/wide/leaf_triangles.hpp), or from SIMD
// blocks of 4 that reject certain misses first (bvh/wide/leaf_blocks.hpp) where a leaf has two
// or more items for a pass, from the copy elsewhere; the same tests and counts in all three.
enum class LeafTriangleSource { by_id, inline_copy, simd_blocks };

// L: the lane set of the node test (bvh/wide/lanes.hpp); the default is the best this build
// has, the others exist so that tests can check that every ISA counts the same.
template <int W, class L = DefaultLanes<W>>
class WideBvhStrategy final : public BvhQueries<WideBvhStrategy<W, L>> {
 public:
  // sort_any_hit: any-hit queries visit hit children nearest first, as closest-hit ones do
  // (any_hit_order=nearest), rather than in slot order. packet: rays per packet of the batch
  // queries (1: ray by ray; 8 or 16: bvh/wide/packet.hpp).
  WideBvhStrategy(const PrimitiveSet& prims, WideBvh<W> bvh, LeafItems items,
                  LeafTriangleSource source, bool sort_any_hit, uint32_t packet, nlohmann::json info,
                  bool packet_simd_leaves = false)
      : prims_(prims), bvh_(std::move(bvh)), items_(std::move(items)), sort_any_hit_(sort_any_hit),
        packet_(packet), packet_simd_leaves_(packet_simd_leaves), info_(std::move(info)) {
    if (source == LeafTriangleSource::by_id) return;
    if (source == LeafTriangleSource::inline_copy) leaf_tris_ = leaf_triangles(prims, bvh_.prims);
    if (source == LeafTriangleSource::simd_blocks) {
      LeafBlocks laid_out = block_leaves(prims, items_, bvh_);
      blocks_ = std::move(laid_out.blocks);
      block_slots_ = laid_out.block_slots;
      leaf_tris_ = std::move(laid_out.scalar);
      info_["leaf_test"] = blocks_.empty() ? "none (no leaf with two triangles, spheres or cones)"
                                           : V4::name;
      info_["block_leaves"] = laid_out.block_leaves;
      info_["scalar_leaves"] = laid_out.scalar_leaves;
      info_["block_cones"] = laid_out.block_cones;  // cone lanes, for the cone pass
    }
    // The references (padded for blocks) and the leaf-ordered copies join the nodes and the
    // split polygons' triangles.
    info_["references"] = bvh_.prims.size();
    add_memory_info(info_,
                    {bvh_.nodes.size() * sizeof(WideNode<W>), bvh_.prims.size() * sizeof(uint32_t),
                     items_.bytes() + leaf_tris_.size() * sizeof(LeafTriangle) +
                         blocks_.size() * sizeof(TriangleBlock)},
                    prims.size());
  }

  nlohmann::json info() const override { return info_; }

  const PrimitiveSet& primitives() const { return prims_; }
  // Depth first over the children whose boxes the cone may meet (a leaf: its items'
  // primitives, padding lanes and a quad's second lane skipped).
  template <class Stats>
  void cone_candidates(const PreparedCone& cone, std::vector<uint32_t>& ids, Stats& stats) const {
    if (bvh_.root_is_leaf) {
      if constexpr (Stats::counting) stats.add(Counter::bound_box);
      if (bvh_.root_count > 0 && cone.overlaps(bvh_.root_box))
        cone_leaf(bvh_.root_first, bvh_.root_count, ids, stats);
      return;
    }
    uint32_t stack[kStackSize];
    int sp = 0;
    uint32_t index = 0;
    for (;;) {
      const WideNode<W>& n = bvh_.nodes[index];
      if constexpr (Stats::counting) {
        stats.add(Counter::node);
        stats.add(Counter::bound_box, n.child_count());
      }
      for (int i = 0; i < W; ++i) {
        if (!(n.lo[0][i] <= n.hi[0][i])) continue;  // an empty slot
        const Box3 box{{n.lo[0][i], n.lo[1][i], n.lo[2][i]}, {n.hi[0][i], n.hi[1][i], n.hi[2][i]}};
        if (!cone.overlaps(box)) continue;
        if (n.count[i] == 0) stack[sp++] = n.child[i];
        else cone_leaf(n.child[i], n.count[i], ids, stats);
      }
      if (sp == 0) return;
      index = stack[--sp];
    }
  }

  // The batch queries in packets (StrategyBase's packet hook).
  uint32_t packet_size() const { return packet_; }
  template <class Stats>
  uint32_t closest_packet(std::span<const Ray> rays, Hit* hits, uint32_t active, Stats& s) const {
    return packet_ == 8 ? WidePacket<W, L, 8>::template run<false>(*this, rays, hits, active, s)
                        : WidePacket<W, L, 16>::template run<false>(*this, rays, hits, active, s);
  }
  template <class Stats>
  uint32_t any_packet(std::span<const Ray> rays, uint32_t active, Stats& s) const {
    return packet_ == 8 ? WidePacket<W, L, 8>::template run<true>(*this, rays, nullptr, active, s)
                        : WidePacket<W, L, 16>::template run<true>(*this, rays, nullptr, active, s);
  }

 private:
  friend class BvhQueries<WideBvhStrategy>;
  template <int, class, int>
  friend struct WidePacket;
  template <int, class, int>
  friend struct PacketLeaves;
  static constexpr int kStackSize = 128 * W;
  using V4 = LeafLanes<W, L>;  // the lanes of the leaf blocks' pass
  using LeafRayType = LeafRay<V4>;

  struct Entry {
    uint32_t child, count;  // count > 0: a leaf
    float tnear;
  };

  // The leaves' tests (bvh/wide/leaf_tests.hpp), over this tree's layout.
  LeafTests<V4> leaf_tests() const {
    return {prims_, items_, bvh_.prims.data(), blocks_.data(), block_slots_,
            leaf_tris_.empty() ? nullptr : leaf_tris_.data()};
  }

  // A leaf laid out in blocks (the packets' lone rays call this directly).
  template <bool Any, class Stats>
  bool block_leaf(uint32_t first, uint32_t count, const PreparedRay& r, const LeafRay<V4>& lr,
                  Hit& best, Stats& stats, bool& found) const {
    return leaf_tests().template block_leaf<Any>(first, count, r, lr, best, stats, found);
  }

  template <class Stats>
  void cone_leaf(uint32_t first, uint32_t count, std::vector<uint32_t>& ids, Stats& stats) const {
    if constexpr (Stats::counting) stats.add(Counter::leaf);
    for (uint32_t p = first; p < first + count; ++p)
      if (is_leaf_item(blocks_, block_slots_, p)) ids.push_back(items_.prim_of(bvh_.prims[p]));
  }

  template <bool Any, class Stats>
  bool leaf(uint32_t first, uint32_t count, const PreparedRay& r, const LeafRay<V4>& lr,
            Hit& best, Stats& stats, bool& found) const {
    if constexpr (Stats::counting) stats.add(Counter::leaf);
    return leaf_tests().template leaf<Any>(first, count, r, lr, best, stats, found);
  }

  template <bool Any, class Stats>
  bool traverse(const PreparedRay& r, Hit& best, Stats& stats) const {
    return traverse<Any>(r, LeafRay<V4>(r), best, stats);
  }
  // ... with the ray's leaf constants already made (the packets' rays have theirs).
  template <bool Any, class Stats>
  bool traverse(const PreparedRay& r, const LeafRay<V4>& lr, Hit& best, Stats& stats) const {
    bool found = false;
    if (bvh_.root_is_leaf) {
      float t;
      if constexpr (Stats::counting) stats.add(Counter::bound_box);
      if (bvh_.root_count == 0 || !slab_test(bvh_.root_box, r, best.t, t)) return false;
      if (leaf<Any>(bvh_.root_first, bvh_.root_count, r, lr, best, stats, found)) return true;
      return found;
    }
    return subtree<Any>(0, r, lr, best, stats, found) || found;
  }

  // The traversal below interior node `index` (0: the whole tree), for the packets' lone rays
  // too; true when occluded (Any), `found` when a closest hit was found.
  template <bool Any, class Stats>
  [[gnu::always_inline]] inline bool subtree(uint32_t index, const PreparedRay& r,
                                             const LeafRay<V4>& lr, Hit& best, Stats& stats,
                                             bool& found) const {
    Entry stack[kStackSize];
    int sp = 0;
    for (;;) {
      const WideNode<W>& n = bvh_.nodes[index];
      if constexpr (Stats::counting) {
        stats.add(Counter::node);
        stats.add(Counter::bound_box, n.child_count());
      }
      alignas(32) float tnear[W];
      uint32_t mask = intersect_children<W, L>(n, r, best.t, tnear);
      if (mask != 0) {
        // The nearest hit child is visited now, the others pushed so that the next nearest
        // ends on top: the visiting order of a full sort by distance, ties by slot. It needs
        // no distance check: its entry distance is <= best.t, which has not changed yet.
        int nearest = __builtin_ctz(mask);
        mask &= mask - 1;
        if (Any && !sort_any_hit_ && mask != 0) {
          // Any hit (any_hit_order=slot): the first occluder found ends the query, whatever
          // its distance, so the children go in slot order (the lowest visited now) unsorted.
          for (uint32_t m = mask; m;) {
            const int i = 31 - __builtin_clz(m);
            m &= ~(1u << i);
            stack[sp++] = {n.child[i], n.count[i], tnear[i]};
          }
        } else if (!Any && mask != 0 && (mask & (mask - 1)) == 0) {
          // Two hit children, the common case: the farther pushed, without a branch on which
          // it is (incoherent rays mispredict that one half the time). The same order as the
          // sort below: by the distances' bits, ties to the lower slot, `nearest`. Closest hit
          // only: in the any-hit traversal GCC then keeps the node pointer in a vector register,
          // which slows shadow rays down.
          const int other = __builtin_ctz(mask);
          const bool swap = std::bit_cast<uint32_t>(tnear[other] + 0.0f) <
                            std::bit_cast<uint32_t>(tnear[nearest] + 0.0f);
          const int far = swap ? nearest : other;
          nearest = swap ? other : nearest;
          stack[sp++] = {n.child[far], n.count[far], tnear[far]};
        } else if (mask != 0) {
          // Sort keys: the entry distance's bits (non-negative floats order as integers; +0.0f
          // turns a -0 from tmin = -0 into +0) above the slot, so ties go to the lower slot.
          uint64_t keys[W];
          int k = 0;
          auto key = [&](int i) {
            return uint64_t(std::bit_cast<uint32_t>(tnear[i] + 0.0f)) << 32 | uint32_t(i);
          };
          keys[k++] = key(nearest);
          while (mask) {
            const int i = __builtin_ctz(mask);
            mask &= mask - 1;
            const uint64_t e = key(i);
            int j = k++;
            while (j > 0 && keys[j - 1] > e) {
              keys[j] = keys[j - 1];
              --j;
            }
            keys[j] = e;
          }
          for (int j = k - 1; j > 0; --j) {
            const int i = int(keys[j] & 0xff);
            stack[sp++] = {n.child[i], n.count[i], tnear[i]};
          }
          nearest = int(keys[0] & 0xff);
        }
        if (n.count[nearest] == 0) {
          index = n.child[nearest];
          continue;
        }
        if (leaf<Any>(n.child[nearest], n.count[nearest], r, lr, best, stats, found)) return true;
      }
      // Pop until an interior node is found, testing leaves on the way.
      for (;;) {
        if (sp == 0) return false;
        const Entry e = stack[--sp];
        if (e.tnear > best.t) continue;
        if (e.count == 0) {
          index = e.child;
          break;
        }
        if (leaf<Any>(e.child, e.count, r, lr, best, stats, found)) return true;
      }
    }
  }

  const PrimitiveSet& prims_;
  WideBvh<W> bvh_;
  LeafItems items_;
  bool sort_any_hit_;
  uint32_t packet_;
  bool packet_simd_leaves_;  // packet_leaves=simd: packet leaves SIMD over the rays
  // Leaves starting below block_slots_ are in blocks_ (slot / kLeafBlock; none: no SIMD pass,
  // block_slots_ = 0); the others are tested by the scalar loop, from leaf_tris_ (the copies of
  // bvh_.prims[block_slots_, end); empty: by id).
  std::vector<TriangleBlock> blocks_;
  uint32_t block_slots_ = 0;
  std::vector<LeafTriangle> leaf_tris_;
  nlohmann::json info_;
};

}  // namespace cb
