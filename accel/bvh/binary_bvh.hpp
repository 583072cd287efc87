// Traversal of the binary BVH, for either bounding volume: stack-based, nearest child first,
// the closest-hit interval shrinking as hits are found, early exit for `occluded`.
#pragma once

#include "accel/bvh/bvh_queries.hpp"
#include "accel/bvh/flat_bvh.hpp"
#include "accel/bvh/leaf_items.hpp"
#include "accel/bvh/node_bounds.hpp"
#include "accel/strategy.hpp"

namespace cb {

template <class Bounds>
class BinaryBvh final : public BvhQueries<BinaryBvh<Bounds>> {
 public:
  BinaryBvh(const PrimitiveSet& prims, FlatBvh bvh, LeafItems items, Bounds bounds,
            nlohmann::json info)
      : prims_(prims),
        bvh_(std::move(bvh)),
        items_(std::move(items)),
        bounds_(std::move(bounds)),
        info_(std::move(info)) {}

  nlohmann::json info() const override { return info_; }

  const PrimitiveSet& primitives() const { return prims_; }
  // Depth first over the nodes whose bounds the cone may meet (a leaf: its items' primitives).
  template <class Stats>
  void cone_candidates(const PreparedCone& cone, std::vector<uint32_t>& ids, Stats& stats) const {
    uint32_t stack[kStackSize];
    int sp = 0;
    if constexpr (Stats::counting) stats.add(Bounds::counter);
    if (!bounds_.cone_test(bvh_, 0, cone)) return;
    uint32_t index = 0;
    for (;;) {
      const BvhNode& n = bvh_.nodes[index];
      if (n.count > 0) {
        if constexpr (Stats::counting) stats.add(Counter::leaf);
        for (uint32_t i = 0; i < n.count; ++i) ids.push_back(items_.prim_of(bvh_.prims[n.offset + i]));
      } else {
        if constexpr (Stats::counting) {
          stats.add(Counter::node);
          stats.add(Bounds::counter, 2);
        }
        const uint32_t c0 = index + 1, c1 = n.offset;
        const bool h0 = bounds_.cone_test(bvh_, c0, cone), h1 = bounds_.cone_test(bvh_, c1, cone);
        if (h0 || h1) {
          if (h0 && h1) stack[sp++] = c1;
          index = h0 ? c0 : c1;
          continue;
        }
      }
      if (sp == 0) return;
      index = stack[--sp];
    }
  }

 private:
  friend class BvhQueries<BinaryBvh>;
  // Depth is bounded by the builders (kMaxBuildDepth plus a balanced remainder).
  static constexpr int kStackSize = 256;

  template <bool Any, class Stats>
  bool traverse(const PreparedRay& r, Hit& best, Stats& stats) const {
    if (prims_.size() == 0) return false;
    struct Entry {
      uint32_t node;
      float tnear;
    };
    Entry stack[kStackSize];
    int sp = 0;
    float t_root;
    if constexpr (Stats::counting) stats.add(Bounds::counter);
    if (!bounds_.test(bvh_, 0, r, best.t, t_root)) return false;
    bool found = false;
    uint32_t index = 0;
    for (;;) {
      const BvhNode& n = bvh_.nodes[index];
      if (n.count > 0) {
        if constexpr (Stats::counting) stats.add(Counter::leaf);
        for (uint32_t i = 0; i < n.count; ++i) {
          const uint32_t ref = bvh_.prims[n.offset + i];
          if constexpr (Any) {
            if (items_.occludes(prims_, ref, r, stats)) return true;
          } else {
            found |= items_.intersect(prims_, ref, r, best, stats);
          }
        }
      } else {
        if constexpr (Stats::counting) {
          stats.add(Counter::node);
          stats.add(Bounds::counter, 2);
        }
        float t0, t1;
        const uint32_t c0 = index + 1, c1 = n.offset;
        const bool h0 = bounds_.test(bvh_, c0, r, best.t, t0);
        const bool h1 = bounds_.test(bvh_, c1, r, best.t, t1);
        if (h0 && h1) {
          const bool first0 = t0 <= t1;
          stack[sp++] = first0 ? Entry{c1, t1} : Entry{c0, t0};
          index = first0 ? c0 : c1;
          continue;
        }
        if (h0 || h1) {
          index = h0 ? c0 : c1;
          continue;
        }
      }
      // Pop the next node that can still hold a closer hit.
      for (;;) {
        if (sp == 0) return found;
        const Entry e = stack[--sp];
        if (e.tnear <= best.t) {
          index = e.node;
          break;
        }
      }
    }
  }

  const PrimitiveSet& prims_;
  FlatBvh bvh_;
  LeafItems items_;
  Bounds bounds_;
  nlohmann::json info_;
};

}  // namespace cb
