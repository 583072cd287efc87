// `octree`: hierarchical subdivision (Glassner 1984), each node split into eight at its centre
// or at cost-chosen planes (in the spirit of Octree-R, Whang et al. 1995). Three traversals:
// `parametric` (top-down, children ordered by the parametric distances of the split planes,
// Revelles, Ureña & Lastra 2000), `point` (Glassner: locate the leaf past the current exit
// from the root, every step) and `neighbour` (each leaf face links to the node across it, of
// the same size or larger, where point location resumes: MacDonald & Booth's ropes, 1990).
// Layout: 16 B per node (split point + child link), 8 B per leaf, and with neighbour links
// 48 B more per leaf (its box and six links).
#pragma once

#include <vector>

#include "accel/common/dda.hpp"
#include "accel/common/leaf_intersect.hpp"
#include "accel/common/mailboxed_strategy.hpp"
#include "accel/common/overlap.hpp"
#include "accel/registry.hpp"

namespace cb {

struct OctNode {
  Vec3 split;      // interior: the point the three split planes pass through
  uint32_t child;  // interior: first of 8 contiguous children (bit a of the index: high on a);
                   // leaf: kOctLeaf | index into the leaf table
};
inline constexpr uint32_t kOctLeaf = 0x80000000u;

struct OctLeaf {
  uint32_t begin, count;  // into the primitive-id array
};

// A leaf's box and, per face (2 * axis + 1 on the high side), the node across it, or
// kOctNoNeighbour on the root box's boundary.
struct OctLeafLinks {
  Box3 box;
  uint32_t across[6];
};
inline constexpr uint32_t kOctNoNeighbour = 0xffffffffu;

enum class OctTraversal { parametric, point, neighbour };

class Octree final : public MailboxedStrategy<Octree> {
 public:
  Octree(const PrimitiveSet& prims, const Params& params);

  nlohmann::json info() const override;
  uint32_t leaf_count() const { return uint32_t(leaves_.size()); }
  std::span<const OctNode> nodes() const { return nodes_; }

  const PrimitiveSet& primitives() const { return prims_; }
  // Top down through the children whose boxes the cone may meet, whatever the traversal.
  template <class Stats>
  void cone_candidates(const PreparedCone& cone, std::vector<uint32_t>& ids, Stats& stats) const {
    if constexpr (Stats::counting) stats.add(Counter::bound_box);
    if (!ids_.empty() && cone.overlaps(box_)) cone_node(0, box_, cone, ids, stats);
  }

 private:
  friend class MailboxedStrategy<Octree>;

  template <class Mailbox, class Stats>
  bool closest_with(const PreparedRay& r, Hit& hit, Stats& stats) const {
    const auto along = [&](float tmax, auto&& visit) { return walk(r, tmax, stats, visit); };
    return closest_in_leaves<Mailbox>(prims_, ids_.data(), r, hit, stats, along);
  }
  template <class Mailbox, class Stats>
  bool any_with(const PreparedRay& r, Stats& stats) const {
    const auto along = [&](float tmax, auto&& visit) { return walk(r, tmax, stats, visit); };
    return any_in_leaves<Mailbox>(prims_, ids_.data(), r, stats, along);
  }

  // The split planes' distances along the ray; a parallel axis gets -inf when the origin is
  // on the high side (already "passed" in the direction of travel) and +inf otherwise.
  void split_distances(const OctNode& n, const PreparedRay& r, float tm[3]) const {
    for (int a = 0; a < 3; ++a)
      tm[a] = crosses_planes(r, a) ? (n.split[a] - r.org[a]) * r.inv_dir[a]
              : ((r.org[a] >= n.split[a]) != bool(r.sign[a])) ? -kInf
                                                               : kInf;
  }

  // Visits the leaves along [r.tmin, tmax] in order: visit(leaf, t_exit) -> stop.
  template <class Stats, class Visit>
  bool walk(const PreparedRay& r, float tmax, Stats& stats, Visit&& visit) const {
    float t0, t1;
    if (ids_.empty() || !clip_to_box(box_, r, tmax, t0, t1)) return false;
    switch (traversal_) {
      case OctTraversal::point: return walk_point(r, t0, t1, stats, visit);
      case OctTraversal::neighbour: return walk_neighbour(r, t0, t1, stats, visit);
      default: return walk_parametric(0, r, t0, t1, stats, visit);
    }
  }

  template <class Stats, class Visit>
  bool walk_parametric(uint32_t n, const PreparedRay& r, float ts, float te, Stats& stats,
                       Visit& visit) const {
    const OctNode& node = nodes_[n];
    if (node.child & kOctLeaf) return visit(leaves_[node.child & ~kOctLeaf], te);
    if constexpr (Stats::counting) stats.add(Counter::node);
    float tm[3];
    split_distances(node, r, tm);
    uint32_t bits = 0;
    for (int a = 0; a < 3; ++a) bits |= uint32_t((tm[a] <= ts) != bool(r.sign[a])) << a;
    // The planes crossed inside (ts, te), in order: each flips one bit of the child index.
    float xt[3];
    int xa[3], nx = 0;
    for (int a = 0; a < 3; ++a)
      if (tm[a] > ts && tm[a] < te) {
        int k = nx++;
        for (; k > 0 && xt[k - 1] > tm[a]; --k) xt[k] = xt[k - 1], xa[k] = xa[k - 1];
        xt[k] = tm[a], xa[k] = a;
      }
    float s = ts;
    for (int k = 0; k <= nx; ++k) {
      const float e = k < nx ? xt[k] : te;
      // Two planes crossed at one t (an edge or corner): the child between them is touched at
      // a point only, and point location skips it too, so both visit the same leaves.
      const bool degenerate = k > 0 && k < nx && s == e;
      if (!degenerate && walk_parametric(node.child + bits, r, s, e, stats, visit)) return true;
      if (k < nx) bits ^= 1u << xa[k], s = e;
    }
    return false;
  }

  template <class Stats, class Visit>
  bool walk_point(const PreparedRay& r, float ts, float te, Stats& stats, Visit& visit) const {
    float t = ts;
    // Each step enters a new leaf (its exit lies strictly beyond t), so the leaves bound it.
    for (std::size_t step = 0; step <= leaves_.size(); ++step) {
      float exit = te;
      const uint32_t leaf = locate(0, r, t, stats, exit);  // lowers exit: before visit reads it
      if (visit(leaves_[leaf], exit)) return true;
      if (!(exit < te)) return false;
      t = exit;
    }
    return false;
  }

  // Point location from node `n` down: the leaf the ray is in just past `t` (at a plane, the
  // side it goes on to), lowering `exit` to the nearest split plane on the way not yet passed.
  template <class Stats>
  uint32_t locate(uint32_t n, const PreparedRay& r, float t, Stats& stats, float& exit) const {
    while (!(nodes_[n].child & kOctLeaf)) {
      if constexpr (Stats::counting) stats.add(Counter::node);
      float tm[3];
      split_distances(nodes_[n], r, tm);
      uint32_t bits = 0;
      for (int a = 0; a < 3; ++a) {
        const bool passed = tm[a] <= t;
        bits |= uint32_t(passed != bool(r.sign[a])) << a;
        if (!passed) exit = std::min(exit, tm[a]);
      }
      n = nodes_[n].child + bits;
    }
    return nodes_[n].child & ~kOctLeaf;
  }

  // Leaf to leaf through the faces' links: the exit is the nearest far face that has a
  // neighbour (the nearest unpassed split plane, as in point location), and point location
  // resumes at the node across it. An exit through an edge or corner (two faces at one t)
  // resumes from the root, so both visit the same leaves.
  template <class Stats, class Visit>
  bool walk_neighbour(const PreparedRay& r, float ts, float te, Stats& stats, Visit& visit) const {
    float t = ts;
    uint32_t from = 0;
    for (std::size_t step = 0; step <= leaves_.size(); ++step) {
      float below = te;  // the planes under `from` only: the exit is taken from the faces
      const uint32_t leaf = locate(from, r, t, stats, below);
      const OctLeafLinks& l = links_[leaf];
      float exit = te;
      int face = -1;
      bool tie = false;
      for (int a = 0; a < 3; ++a) {
        const int f = 2 * a + (r.sign[a] ? 0 : 1);
        if (!crosses_planes(r, a) || l.across[f] == kOctNoNeighbour) continue;
        const float plane = r.sign[a] ? l.box.lo[a] : l.box.hi[a];
        const float tf = (plane - r.org[a]) * r.inv_dir[a];
        if (tf < exit) exit = tf, face = f, tie = false;
        else if (tf == exit && face >= 0) tie = true;
      }
      if (visit(leaves_[leaf], exit)) return true;
      if (!(exit < te)) return false;
      t = exit;
      from = tie ? 0 : l.across[face];
    }
    return false;
  }

  template <class Stats>
  void cone_node(uint32_t n, const Box3& box, const PreparedCone& cone, std::vector<uint32_t>& ids,
                 Stats& stats) const {
    const OctNode& node = nodes_[n];
    if (node.child & kOctLeaf) {
      const OctLeaf& leaf = leaves_[node.child & ~kOctLeaf];
      count_leaf(leaf.count, stats);
      ids.insert(ids.end(), ids_.begin() + leaf.begin, ids_.begin() + leaf.begin + leaf.count);
      return;
    }
    if constexpr (Stats::counting) {
      stats.add(Counter::node);
      stats.add(Counter::bound_box, 8);
    }
    for (uint32_t c = 0; c < 8; ++c) {
      Box3 child = box;
      for (int a = 0; a < 3; ++a) (c >> a & 1u ? child.lo : child.hi)[a] = node.split[a];
      if (cone.overlaps(child)) cone_node(node.child + c, child, cone, ids, stats);
    }
  }

  const PrimitiveSet& prims_;
  nlohmann::json params_;
  OctTraversal traversal_ = OctTraversal::parametric;
  float pad_ = 0.0f;
  double build_ms_ = 0.0;
  Box3 box_;
  std::vector<OctNode> nodes_;
  std::vector<OctLeaf> leaves_;
  std::vector<OctLeafLinks> links_;  // per leaf, for the neighbour traversal only
  std::vector<uint32_t> ids_;
  std::vector<uint32_t> leaf_depth_;  // per leaf, for the histogram
};

StrategyEntry octree_entry();

}  // namespace cb
