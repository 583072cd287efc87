// The kd-tree builders (SAH over event lists, spatial median) and what they share: the caps,
// the node and leaf writer that enforces them, and the padded exact assignment of a node's
// primitives to its two children.
#pragma once

#include <atomic>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "accel/kdtree/kd_node.hpp"
#include "core/bounds.hpp"
#include "scene/primitive_set.hpp"

namespace cb {

struct KdLimits {
  int max_depth = 0;
  uint64_t max_nodes = 0, max_refs = 0;
  float pad = 0.0f;  // the padding of every node box (overlap_pad of the scene)
};

struct SahCosts {
  double traversal = 1.0, intersection = 1.5;
  double empty_bonus = 0.0;  // a split with an empty side costs (1 - empty_bonus) times as much
};

struct MedianSettings {
  uint32_t leaf_size = 4;
  bool round_robin = false;  // the axis by depth; otherwise the node's longest axis
};

// Both builders start from node 0 over `root` (the padded scene box) holding every primitive.
void build_kd_sah(const PrimitiveSet& prims, const Box3& root, const SahCosts& costs,
                  const KdLimits& limits, KdTreeData& out);
void build_kd_median(const PrimitiveSet& prims, const Box3& root, const MedianSettings& settings,
                     const KdLimits& limits, KdTreeData& out);

// The two halves of `box` at x[axis] = split.
Box3 below_box(const Box3& box, int axis, float split);
Box3 above_box(const Box3& box, int axis, float split);

// Primitive `id` against a child: the padded exact overlap test of the octree and grid.
bool in_child(const PrimitiveSet& prims, uint32_t id, const Box3& child, float pad);

// The running totals a parallel build's writers stop it by: nodes (both children counted at a
// split), and references (ids written plus references waiting in lists not yet made leaves).
// The writers of one build (its subtrees are written apart and spliced in afterwards) add to
// them every kKdTotalsBatch splits. `refs_dropped` sums the decreases of `refs` (a split whose
// children hold fewer references than it, which only rounding in the exact tests can make).
struct KdTotals {
  std::atomic<uint64_t> nodes{1};
  std::atomic<int64_t> refs{0};
  std::atomic<uint64_t> refs_dropped{0};
  std::atomic<bool> over_cap{false};
};
inline constexpr uint32_t kKdTotalsBatch = 256;

// Thrown by a parallel build's writers once a total passes a cap. The serial build counts
// in depth-first order, which a parallel build does not know, so the build is then made again
// serially: its error (or tree, if the serial order never passes the cap) is the answer.
struct KdOverCap {};

// Appends the nodes and leaves in depth-first order and stops the build with a UsageError
// naming the cap it would exceed. References waiting in lists not yet made leaves count
// towards max_refs (each list's primitives end in at least one leaf below it).
class KdWriter {
 public:
  // A serial build's writer, starting node 0 with `first_list` references waiting.
  KdWriter(KdTreeData& out, const KdLimits& limits, uint64_t first_list);
  // A writer of a parallel build, for the whole tree or a subtree spliced in later
  // (splice_above), from its node 0 (counted in `totals` already). It throws KdOverCap.
  KdWriter(KdTreeData& out, const KdLimits& limits, KdTotals& totals);
  ~KdWriter();  // adds what a parallel build's writer has not added to the totals yet
  KdWriter(const KdWriter&) = delete;
  KdWriter& operator=(const KdWriter&) = delete;
  // A leaf at node n holding `ids`, which were counted as waiting.
  void leaf(uint32_t n, std::span<const uint32_t> ids, int depth);
  // Node n becomes interior: its below child is appended now (it is n + 1: n is the last node
  // appended), the above child when `above` is called, after the below subtree.
  uint32_t split(uint32_t n, int axis, float pos, uint64_t parent_refs, uint64_t below_refs,
                 uint64_t above_refs);
  uint32_t above(uint32_t n);
  // As `above`, with the above child's subtree written apart (from its own node 0).
  void splice_above(uint32_t n, const KdTreeData& subtree);
  KdTotals& totals() { return *shared_; }  // a parallel build's writer

 private:
  void check_caps_in_order() const;
  void check_caps_shared(int64_t refs_change);
  void add_to_totals();
  KdTreeData& out_;
  KdLimits limits_;
  uint64_t refs_ = 0;              // a serial build's: written or waiting
  KdTotals* shared_ = nullptr;     // a parallel build's, and what it has not added to them yet:
  uint32_t splits_ = 0;
  int64_t refs_change_ = 0;
  uint64_t refs_dropped_ = 0;
};

}  // namespace cb
