// `kdtree`: an axis-aligned BSP tree (Bentley 1975; Kaplan 1985), built by the surface area
// heuristic over sorted event lists with perfect splits (Wald & Havran 2006) or by spatial
// median splits, and traversed front to back with an explicit stack (Havran's recursive
// traversal, 2000). Primitives near a split plane are referenced on both sides (padded exact
// overlap, as in the octree), so the leaves' parameter intervals may be decided in float. The
// leaves are tested as the default bvh's are: laid out in SIMD blocks of 4 that reject certain
// misses at once (accel/bvh/wide/leaf_tests.hpp), with the same tests and counts as one by one.
#pragma once

#include "accel/bvh/wide/leaf_tests.hpp"
#include "accel/common/dda.hpp"
#include "accel/common/leaf_intersect.hpp"
#include "accel/common/mailboxed_strategy.hpp"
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
    walk(r, hit.t, stats, [&](const KdLeaf& leaf, float t_exit) {
      count_leaf(leaf.count, stats);
      tests.template leaf<false>(leaf.begin, leaf.count, r, lr, hit, stats, found,
                                 MailboxSkip<Mailbox>{mb});
      // A primitive of this leaf may be hit beyond it, where a later leaf may hold a nearer
      // one: the hit is kept as a bound and accepted once the walk has passed it.
      return hit.t <= t_exit;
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
  // and which axes it crosses planes on, gathered once per query.
  struct RayAxes {
    float org[3], inv[3];
    bool crosses[3];
    bool negative[3];
    explicit RayAxes(const PreparedRay& r)
        : org{r.org.x, r.org.y, r.org.z}, inv{r.inv_dir.x, r.inv_dir.y, r.inv_dir.z} {
      for (int a = 0; a < 3; ++a) crosses[a] = crosses_planes(r, a), negative[a] = r.sign[a];
    }
    // The distance to the plane x[a] = split. A direction component with no finite reciprocal
    // never crosses it: -inf when the origin is on the side the ray is taken to go on to (the
    // above side for a +0 component, the below side for -0; an origin in the plane counts as
    // above), +inf otherwise, as the octree's split_distances.
    float plane_distance(int a, float split) const {
      if (crosses[a]) return (split - org[a]) * inv[a];
      return ((org[a] >= split) != negative[a]) ? -kInf : kInf;
    }
  };

  // Visits the leaves along [r.tmin, tmax] front to back: visit(leaf, t_exit) -> stop. Each
  // interior node splits its interval [ts, te] at the plane's distance tp: the child the ray is
  // in at ts first ("passed": tp <= ts puts it on the side the ray goes on to), the other one
  // only when the plane is crossed strictly inside (ts, te). A ray touching the other child at
  // one point only (starting on the plane, or leaving the node on it) skips it: primitives
  // within the padding of the plane are in both children.
  template <class Stats, class Visit>
  bool walk(const PreparedRay& r, float tmax, Stats& stats, Visit&& visit) const {
    float ts, te;
    if (tree_.nodes.empty() || !clip_to_box(box_, r, tmax, ts, te)) return false;
    struct Pending {
      uint32_t node;
      float ts, te;
    };
    Pending stack[kKdMaxDepth + 1];
    int sp = 0;
    const RayAxes ray(r);
    uint32_t n = 0;
    for (;;) {
      const KdNode* node = &tree_.nodes[n];
      while (!node->is_leaf()) {
        if constexpr (Stats::counting) stats.add(Counter::node);
        const int a = node->axis();
        const float tp = ray.plane_distance(a, node->split);
        const bool passed = tp <= ts;
        const bool above_first = passed != ray.negative[a];
        const uint32_t below = n + 1, above = node->index();
        n = above_first ? above : below;
        if (!passed && tp < te) {
          stack[sp++] = {above_first ? below : above, tp, te};
          te = tp;
        }
        node = &tree_.nodes[n];
      }
      if (visit(slots_[node->index()], te)) return true;
      if (sp == 0) return false;
      --sp;
      n = stack[sp].node, ts = stack[sp].ts, te = stack[sp].te;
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
    if (cone.overlaps(below)) cone_node(n + 1, below, cone, ids, stats);
    if (cone.overlaps(above)) cone_node(node.index(), above, cone, ids, stats);
  }

  const PrimitiveSet& prims_;
  nlohmann::json params_;
  float pad_ = 0.0f;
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
