// The kd-tree builders (SAH over event lists, spatial median) and what they share: the caps,
// the node and leaf writer that enforces them, and the padded exact assignment of a node's
// primitives to its two children.
#pragma once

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

// Appends the nodes and leaves in depth-first order and stops the build with a UsageError
// naming the cap it would exceed. References waiting in lists not yet made leaves count
// towards max_refs (each list's primitives end in at least one leaf below it).
class KdWriter {
 public:
  KdWriter(KdTreeData& out, const KdLimits& limits, uint64_t first_list);
  // A leaf at node n holding `ids`, which were counted as waiting.
  void leaf(uint32_t n, std::span<const uint32_t> ids, int depth);
  // Node n becomes interior: its below child is appended now (it is n + 1: n is the last node
  // appended), the above child when `above` is called, after the below subtree.
  uint32_t split(uint32_t n, int axis, float pos, uint64_t parent_refs, uint64_t below_refs,
                 uint64_t above_refs);
  uint32_t above(uint32_t n);

 private:
  void check_refs() const;
  KdTreeData& out_;
  KdLimits limits_;
  uint64_t waiting_ = 0;
};

}  // namespace cb
