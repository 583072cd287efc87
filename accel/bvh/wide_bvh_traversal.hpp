// Traversal of the W-wide BVH: one SIMD test of all children per node, hit children visited
// nearest first (sorted by entry distance, ties by slot), the interval shrinking with each hit.
#pragma once

#include "bvh/wide_bvh.hpp"
#include "bvh/wide_node_test.hpp"
#include "strategy.hpp"

namespace cb {

template <int W>
class WideBvhStrategy final : public StrategyBase<WideBvhStrategy<W>> {
 public:
  WideBvhStrategy(const PrimitiveSet& prims, WideBvh<W> bvh, nlohmann::json info)
      : prims_(prims), bvh_(std::move(bvh)), info_(std::move(info)) {}

  template <class Stats>
  bool closest(const PreparedRay& r, Hit& hit, Stats& stats) const {
    return traverse<false>(r, hit, stats);
  }
  template <class Stats>
  bool any(const PreparedRay& r, Stats& stats) const {
    Hit unused;
    unused.t = r.tmax;
    return traverse<true>(r, unused, stats);
  }
  nlohmann::json info() const override { return info_; }

 private:
  static constexpr int kStackSize = 128 * W;

  struct Entry {
    uint32_t child, count;  // count > 0: a leaf
    float tnear;
  };

  template <bool Any, class Stats>
  bool leaf(uint32_t first, uint32_t count, const PreparedRay& r, Hit& best, Stats& stats,
            bool& found) const {
    if constexpr (Stats::counting) stats.add(Counter::leaf);
    for (uint32_t i = 0; i < count; ++i) {
      const uint32_t id = bvh_.prims[first + i];
      if constexpr (Any) {
        if (prims_.occludes(id, r, stats)) return true;
      } else {
        found |= prims_.intersect(id, r, best, stats);
      }
    }
    return false;
  }

  template <bool Any, class Stats>
  bool traverse(const PreparedRay& r, Hit& best, Stats& stats) const {
    bool found = false;
    if (bvh_.root_is_leaf) {
      float t;
      if constexpr (Stats::counting) stats.add(Counter::bound_box);
      if (bvh_.root_count == 0 || !slab_test(bvh_.root_box, r, best.t, t)) return false;
      if (leaf<Any>(bvh_.root_first, bvh_.root_count, r, best, stats, found)) return true;
      return found;
    }
    Entry stack[kStackSize];
    int sp = 0;
    uint32_t index = 0;
    for (;;) {
      const WideNode<W>& n = bvh_.nodes[index];
      if constexpr (Stats::counting) {
        stats.add(Counter::node);
        stats.add(Counter::bound_box, n.child_count());
      }
      alignas(32) float tnear[W];
      uint32_t mask = intersect_children<W>(n, r, best.t, tnear);
      // Push hit children so that the nearest ends on top: sort the few hits by distance.
      Entry hits[W];
      int k = 0;
      while (mask) {
        const int i = __builtin_ctz(mask);
        mask &= mask - 1;
        Entry e{n.child[i], n.count[i], tnear[i]};
        int j = k++;
        while (j > 0 && hits[j - 1].tnear > e.tnear) {  // insertion sort, stable on ties
          hits[j] = hits[j - 1];
          --j;
        }
        hits[j] = e;
      }
      for (int j = k - 1; j >= 0; --j) stack[sp++] = hits[j];
      // Pop until an interior node is found, testing leaves on the way.
      for (;;) {
        if (sp == 0) return found;
        const Entry e = stack[--sp];
        if (e.tnear > best.t) continue;
        if (e.count == 0) {
          index = e.child;
          break;
        }
        if (leaf<Any>(e.child, e.count, r, best, stats, found)) return true;
      }
    }
  }

  const PrimitiveSet& prims_;
  WideBvh<W> bvh_;
  nlohmann::json info_;
};

}  // namespace cb
