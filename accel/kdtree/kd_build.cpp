// What both kd-tree builders share: child boxes, the padded exact assignment, and the writer
// that lays the nodes out depth first and enforces max_nodes and max_refs.
#include "accel/kdtree/kd_build.hpp"

#include <stdexcept>

#include "accel/common/overlap.hpp"
#include "core/error.hpp"

namespace cb {

Box3 below_box(const Box3& box, int axis, float split) {
  Box3 b = box;
  b.hi[axis] = split;
  return b;
}

Box3 above_box(const Box3& box, int axis, float split) {
  Box3 b = box;
  b.lo[axis] = split;
  return b;
}

bool in_child(const PrimitiveSet& prims, uint32_t id, const Box3& child, float pad) {
  return prim_box_overlap(prims, id, padded(child, pad), Assign::exact, pad);
}

namespace {

[[noreturn]] void refuse_refs(const KdLimits& limits) {
  throw UsageError("strategy 'kdtree': more than max_refs=" + std::to_string(limits.max_refs) +
                   " leaf references; lower max_depth or raise max_refs");
}

}  // namespace

KdWriter::KdWriter(KdTreeData& out, const KdLimits& limits, uint64_t first_list)
    : out_(out), limits_(limits), refs_(first_list) {
  out_.nodes.assign(1, KdNode{0.0f, KdNode::kKdLeaf});
  if (refs_ > limits_.max_refs) refuse_refs(limits_);
}

KdWriter::KdWriter(KdTreeData& out, const KdLimits& limits, KdTotals& totals)
    : out_(out), limits_(limits), shared_(&totals) {
  out_.nodes.assign(1, KdNode{0.0f, KdNode::kKdLeaf});
}

// The serial build: the nodes appended so far and the references written or waiting, in
// depth-first order.
void KdWriter::check_caps_in_order() const {
  // max_nodes is at most kKdMaxNodes (the parameter's range), so indices fit in 30 bits.
  if (out_.nodes.size() + 2 > limits_.max_nodes)
    throw UsageError("strategy 'kdtree': more than max_nodes=" +
                     std::to_string(limits_.max_nodes) +
                     " nodes; lower max_depth or raise max_nodes");
  if (refs_ > limits_.max_refs) refuse_refs(limits_);
}

KdWriter::~KdWriter() {
  if (shared_) add_to_totals();
}

void KdWriter::add_to_totals() {
  shared_->nodes += 2 * uint64_t(splits_);
  shared_->refs += refs_change_;
  shared_->refs_dropped += refs_dropped_;
  splits_ = 0, refs_change_ = 0, refs_dropped_ = 0;
}

// A parallel build: the shared totals, which pass a cap if the serial order ever does (nodes
// only grow; references only grow but for the drops, which the builder checks at the end).
// Adding to them in batches keeps the writers of different threads off one cache line.
void KdWriter::check_caps_shared(int64_t refs_change) {
  if (shared_->over_cap.load(std::memory_order_relaxed)) throw KdOverCap{};
  ++splits_;
  refs_change_ += refs_change;
  if (refs_change < 0) refs_dropped_ += uint64_t(-refs_change);
  if (splits_ < kKdTotalsBatch) return;
  add_to_totals();
  const int64_t refs = shared_->refs;
  if (shared_->nodes > limits_.max_nodes || (refs > 0 && uint64_t(refs) > limits_.max_refs)) {
    shared_->over_cap = true;
    throw KdOverCap{};
  }
}

void KdWriter::leaf(uint32_t n, std::span<const uint32_t> ids, int depth) {
  out_.nodes[n] = KdNode{0.0f, KdNode::kKdLeaf | uint32_t(out_.leaves.size()) << 2};
  out_.leaves.push_back({uint32_t(out_.ids.size()), uint32_t(ids.size())});
  out_.ids.insert(out_.ids.end(), ids.begin(), ids.end());
  out_.leaf_depth.push_back(uint32_t(depth));
}

uint32_t KdWriter::split(uint32_t n, int axis, float pos, uint64_t parent_refs,
                         uint64_t below_refs, uint64_t above_refs) {
  if (shared_) {
    check_caps_shared(int64_t(below_refs + above_refs) - int64_t(parent_refs));
  } else {
    refs_ = refs_ - parent_refs + below_refs + above_refs;
    check_caps_in_order();
  }
  if (out_.nodes.size() != std::size_t(n) + 1)
    throw std::logic_error("kdtree: a split node must be the last one appended");
  out_.nodes[n] = KdNode{pos, uint32_t(axis)};
  out_.nodes.push_back(KdNode{0.0f, KdNode::kKdLeaf});
  return n + 1;
}

uint32_t KdWriter::above(uint32_t n) {
  const uint32_t a = uint32_t(out_.nodes.size());
  out_.nodes[n].bits |= a << 2;
  out_.nodes.push_back(KdNode{0.0f, KdNode::kKdLeaf});
  return a;
}

void KdWriter::splice_above(uint32_t n, const KdTreeData& subtree) {
  const uint32_t first_node = uint32_t(out_.nodes.size());
  const uint32_t first_leaf = uint32_t(out_.leaves.size());
  const uint32_t first_id = uint32_t(out_.ids.size());
  out_.nodes[n].bits |= first_node << 2;
  out_.nodes.reserve(out_.nodes.size() + subtree.nodes.size());
  for (const KdNode& node : subtree.nodes)  // both kinds link by index: above child, or leaf
    out_.nodes.push_back(
        KdNode{node.split, node.bits + ((node.is_leaf() ? first_leaf : first_node) << 2)});
  out_.leaves.reserve(out_.leaves.size() + subtree.leaves.size());
  for (const KdLeaf& l : subtree.leaves) out_.leaves.push_back({l.begin + first_id, l.count});
  out_.ids.insert(out_.ids.end(), subtree.ids.begin(), subtree.ids.end());
  out_.leaf_depth.insert(out_.leaf_depth.end(), subtree.leaf_depth.begin(),
                         subtree.leaf_depth.end());
}

}  // namespace cb
