// `kdtree`: an axis-aligned BSP tree (Bentley 1975; Kaplan 1985), built by the surface area
// heuristic over sorted event lists with perfect splits (Wald & Havran 2006) or by spatial
// median splits, and traversed front to back with an explicit stack (Havran's recursive
// traversal, 2000). A primitive is in each child its part within the padding of the child's box
// meets (padded exact overlap, as in the octree), except a sliver within the padding beyond a
// split plane, and the walk visits each child the ray passes within twice the padding of
// (walk, below), so the leaves' parameter intervals may be decided in float. The leaves are
// tested as the default bvh's are: laid out in SIMD blocks of 4 that reject certain
// misses at once (accel/bvh/wide/leaf_tests.hpp), with the same tests and counts as one by one.
#pragma once

#include "accel/bvh/wide/leaf_tests.hpp"
#include "accel/common/dda.hpp"
#include "accel/common/leaf_intersect.hpp"
#include "accel/common/mailboxed_strategy.hpp"
#include "accel/common/overlap.hpp"
#include "accel/kdtree/kd_node.hpp"
#include "accel/registry.hpp"

namespace cb {

class KdTree final : public MailboxedStrategy<KdTree> {
 public:
  KdTree(const PrimitiveSet& prims, const Params& params);

  nlohmann::json info() const override;
  const KdTreeData& tree() const { return tree_; }

  const PrimitiveSet& primitives() const { return prims_; }
  // Top down through the children whose boxes the cone may meet.
  template <class Stats>
  void cone_candidates(const PreparedCone& cone, std::vector<uint32_t>& ids, Stats& stats) const {
    if constexpr (Stats::counting) stats.add(Counter::bound_box);
    if (!tree_.nodes.empty() && cone.overlaps(box_)) cone_node(0, box_, cone, ids, stats);
  }

 private:
  friend class MailboxedStrategy<KdTree>;

  using V4 = DefaultLanes<4>;  // the lanes of the leaf blocks' pass

  LeafTests<V4> leaf_tests() const {
    return {prims_, items_, refs_.data(), blocks_.data(), block_slots_, leaf_tris_.data()};
  }

  template <class Mailbox, class Stats>
  bool closest_with(const PreparedRay& r, Hit& hit, Stats& stats) const {
    Mailbox mb;
    const LeafRay<V4> lr(r);
    const LeafTests<V4> tests = leaf_tests();
    bool found = false;
    walk(r, hit.t, stats, [&](const KdLeaf& leaf, float bound) {
      count_leaf(leaf.count, stats);
      tests.template leaf<false>(leaf.begin, leaf.count, r, lr, hit, stats, found,
                                 MailboxSkip<Mailbox>{mb});
      // A primitive of this leaf may be hit beyond it, where a later leaf may hold a nearer
      // one: the hit is kept as a bound and accepted once no later leaf can hold a nearer one.
      return hit.t < bound;
    });
    return found;
  }
  template <class Mailbox, class Stats>
  bool any_with(const PreparedRay& r, Stats& stats) const {
    Mailbox mb;
    const LeafRay<V4> lr(r);
    const LeafTests<V4> tests = leaf_tests();
    Hit unused;
    bool found = false;
    return walk(r, r.tmax, stats, [&](const KdLeaf& leaf, float) {
      count_leaf(leaf.count, stats);
      return tests.template leaf<true>(leaf.begin, leaf.count, r, lr, unused, stats, found,
                                       MailboxSkip<Mailbox>{mb});
    });
  }

  // Lays the leaves out for the tests: slots_, refs_, items_, blocks_ and leaf_tris_ from
  // tree_, a polygon of more than `split_polygons_over` triangles as its triangles.
  void lay_out_leaves(uint32_t split_polygons_over);

  // The ray's origin and reciprocal direction as plain arrays (glm's operator[] is a switch),
  // which axes it crosses planes on, and on those the parameter distance it takes to move
  // `reach` along the axis, gathered once per query.
  struct RayAxes {
    float org[3], inv[3], margin[3];
    bool crosses[3];
    bool negative[3];
    RayAxes(const PreparedRay& r, float reach)
        : org{r.org.x, r.org.y, r.org.z}, inv{r.inv_dir.x, r.inv_dir.y, r.inv_dir.z} {
      for (int a = 0; a < 3; ++a) {
        crosses[a] = crosses_planes(r, a), negative[a] = r.sign[a];
        margin[a] = crosses[a] ? reach * std::abs(inv[a]) : 0.0f;
      }
    }
  };

  // Visits the leaves along [r.tmin, tmax] front to back: visit(leaf, bound) -> stop, where no
  // leaf still to come holds a primitive hit before `bound`. A primitive is in every leaf its
  // part within the padding of the leaf's box could be hit in, except where that part is only
  // a sliver within the padding beyond a split plane (kd_sah.cpp): so each child is visited
  // where the ray passes within twice the padding (reach_) of it, which the rounding of the
  // plane distances cannot undo. An interior node splits the interval [ts, te] at the plane's
  // distance tp: the near child on [ts, tp + m], the far one on [tp - m, te], m the ray's
  // parameter distance for reach_ along the axis; a ray parallel to the plane is in the child
  // its origin is within reach_ of, or in both. Each pending child keeps the least start of
  // those under it (`bound`): a hit before it cannot be beaten by a later leaf.
  template <class Stats, class Visit>
  bool walk(const PreparedRay& r, float tmax, Stats& stats, Visit&& visit) const {
    float ts, te;
    if (tree_.nodes.empty() || !clip_to_box(clip_box_, r, tmax, ts, te)) return false;
    struct Pending {
      uint32_t node;
      float ts, te, bound;
    };
    Pending stack[kKdMaxDepth + 1];
    int sp = 0;
    float bound = kInf;  // the least start pending
    const RayAxes ray(r, reach_);
    uint32_t n = 0;
    for (;;) {
      const KdNode* node = &tree_.nodes[n];
      while (!node->is_leaf()) {
        if constexpr (Stats::counting) stats.add(Counter::node);
        const int a = node->axis();
        const uint32_t below = n + 1, above = node->index();
        // The plane's distance tp and the margin m around it. A ray parallel to the plane is on
        // one side of it (tp = -inf: the side it is taken to go on to, the above side for a +0
        // component and the below side for -0; +inf: the other), or within reach_ of it: both.
        float tp, m;
        if (ray.crosses[a]) {
          tp = (node->split - ray.org[a]) * ray.inv[a], m = ray.margin[a];
        } else if (std::abs(ray.org[a] - node->split) <= reach_) {
          tp = 0.0f, m = kInf;
        } else {
          tp = ((ray.org[a] >= node->split) != ray.negative[a]) ? -kInf : kInf, m = 0.0f;
        }
        const float near_end = tp + m, far_start = tp - m;
        // Branches, not selects, on the comparisons and on the direction's sign: the next
        // node's load is then speculated rather than waiting for them (with selects the walk
        // is far slower for the same steps). NaN (an overflowing distance less an infinite
        // margin) visits: the safe side.
        const auto step = [&](uint32_t near, uint32_t far) __attribute__((always_inline)) {
          if (ts > near_end) {
            n = far;
          } else if (far_start > te) {
            n = near;
          } else {
            const float start = far_start > ts ? far_start : ts;
            bound = start < bound ? start : bound;
            stack[sp++] = {far, start, te, bound};
            te = near_end < te ? near_end : te;
            n = near;
          }
        };
        if (ray.negative[a]) step(above, below);
        else step(below, above);
        node = &tree_.nodes[n];
      }
      if (visit(slots_[node->index()], bound)) return true;
      if (sp == 0) return false;
      --sp;
      n = stack[sp].node, ts = stack[sp].ts, te = stack[sp].te;
      bound = sp > 0 ? stack[sp - 1].bound : kInf;
    }
  }

  template <class Stats>
  void cone_node(uint32_t n, const Box3& box, const PreparedCone& cone, std::vector<uint32_t>& ids,
                 Stats& stats) const {
    const KdNode& node = tree_.nodes[n];
    if (node.is_leaf()) {
      const KdLeaf& leaf = slots_[node.index()];
      count_leaf(leaf.count, stats);
      for (uint32_t p = leaf.begin; p < leaf.begin + leaf.count; ++p)
        if (is_leaf_item(blocks_, block_slots_, p)) ids.push_back(items_.prim_of(refs_[p]));
      return;
    }
    if constexpr (Stats::counting) {
      stats.add(Counter::node);
      stats.add(Counter::bound_box, 2);
    }
    Box3 below = box, above = box;
    below.hi[node.axis()] = above.lo[node.axis()] = node.split;
    // Within reach of a child, as the ray walk (a primitive's sliver beyond a plane is not in
    // the child past it).
    if (cone.overlaps(padded(below, reach_))) cone_node(n + 1, below, cone, ids, stats);
    if (cone.overlaps(padded(above, reach_))) cone_node(node.index(), above, cone, ids, stats);
  }

  const PrimitiveSet& prims_;
  nlohmann::json params_;
  float pad_ = 0.0f;
  float reach_ = 0.0f;  // how near a child the walks visit it: twice the padding
  Box3 clip_box_;       // the root box padded by the padding again: where rays are walked
  int max_depth_ = 0;
  double traversal_cost_ = 0.0, intersection_cost_ = 0.0;  // the SAH's (reported for both)
  double build_ms_ = 0.0;
  Box3 box_;
  KdTreeData tree_;  // as built
  // The leaves as the queries test them (accel/bvh/wide/leaf_blocks.hpp): the tree's leaves
  // renumbered into refs_ (slots_ parallel to tree_.leaves), those worth it in blocks_, the
  // others' copies in leaf_tris_; items_ has the split polygons' triangles.
  LeafItems items_;
  std::vector<KdLeaf> slots_;
  std::vector<uint32_t> refs_;
  std::vector<TriangleBlock> blocks_;
  uint32_t block_slots_ = 0;
  std::vector<LeafTriangle> leaf_tris_;
  std::size_t block_leaves_ = 0;
};

StrategyEntry kdtree_entry();

}  // namespace cb
