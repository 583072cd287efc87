// The top-down recursion shared by the median and SAH builders: a node's primitive range is
// split by a pluggable rule and both halves recurse — in parallel for large ranges (oneTBB).
// Node slots come from an atomic counter, so their numbering varies between runs, but the
// tree's shape does not: each range is partitioned by the same deterministic rule.
#pragma once

#include <algorithm>
#include <atomic>
#include <span>

#include <tbb/task_group.h>

#include "bvh/build_tree.hpp"

namespace cb {

inline Box3 bounds_of(std::span<const BuildPrim> prims) {
  Box3 b;
  for (const BuildPrim& p : prims) b.extend(p.box);
  return b;
}

inline Box3 centroid_bounds_of(std::span<const BuildPrim> prims) {
  Box3 b;
  for (const BuildPrim& p : prims) b.extend(p.centroid);
  return b;
}

// Strict total order along an axis: centroid, then id, so that sorting is deterministic.
inline bool centroid_less(const BuildPrim& a, const BuildPrim& b, int axis) {
  return a.centroid[axis] < b.centroid[axis] ||
         (a.centroid[axis] == b.centroid[axis] && a.id < b.id);
}

// Object median on the longest centroid axis: always splits a range of two or more.
inline uint32_t split_at_median(std::span<BuildPrim> prims) {
  const int axis = max_dimension(centroid_bounds_of(prims).extent());
  const uint32_t mid = uint32_t(prims.size() / 2);
  std::nth_element(prims.begin(), prims.begin() + mid, prims.end(),
                   [axis](const BuildPrim& a, const BuildPrim& b) { return centroid_less(a, b, axis); });
  return mid;
}

// `split(range, box)` partitions the range in place and returns the size of the left part, or
// 0 to make a leaf. A split that is not a real one (0 or the whole range) on a range that must
// be split, or a range deeper than kMaxBuildDepth, falls back to the object median so the tree
// depth stays bounded (the traversal stack relies on it).
inline constexpr uint32_t kMaxBuildDepth = 96;
inline constexpr std::size_t kParallelBuildThreshold = 4096;

template <class SplitRule>
class TopDownBuilder {
 public:
  TopDownBuilder(std::vector<BuildPrim>& prims, const BuildSettings& s, SplitRule& split)
      : prims_(prims), settings_(s), split_(split) {
    tree_.nodes.resize(2 * prims.size());
  }

  BuildTree run() {
    tree_.root = next_.fetch_add(1);
    tbb::task_group group;
    build(tree_.root, 0, uint32_t(prims_.size()), 0, group);
    group.wait();
    tree_.nodes.resize(next_.load());
    tree_.prim_order.resize(prims_.size());
    for (std::size_t i = 0; i < prims_.size(); ++i) tree_.prim_order[i] = prims_[i].id;
    return std::move(tree_);
  }

 private:
  void build(uint32_t index, uint32_t begin, uint32_t end, uint32_t depth, tbb::task_group& group) {
    std::span<BuildPrim> range(prims_.data() + begin, end - begin);
    BuildNode& node = tree_.nodes[index];
    node.box = bounds_of(range);
    const uint32_t n = end - begin;
    uint32_t left = 0;
    if (n > 1) left = depth < kMaxBuildDepth ? split_(range, node.box) : split_at_median(range);
    if (left == 0 || left >= n) {
      if (n <= settings_.leaf_size) {
        node.first = begin;
        node.count = n;
        return;
      }
      left = split_at_median(range);
    }
    node.child[0] = next_.fetch_add(1);
    node.child[1] = next_.fetch_add(1);
    const uint32_t c0 = node.child[0], c1 = node.child[1];
    if (n >= kParallelBuildThreshold) {
      group.run([=, this, &group] { build(c0, begin, begin + left, depth + 1, group); });
      build(c1, begin + left, end, depth + 1, group);
    } else {
      build(c0, begin, begin + left, depth + 1, group);
      build(c1, begin + left, end, depth + 1, group);
    }
  }

  std::vector<BuildPrim>& prims_;
  const BuildSettings& settings_;
  SplitRule& split_;
  BuildTree tree_;
  std::atomic<uint32_t> next_{0};
};

template <class SplitRule>
BuildTree build_top_down(std::vector<BuildPrim>& prims, const BuildSettings& s, SplitRule split) {
  return TopDownBuilder<SplitRule>(prims, s, split).run();
}

}  // namespace cb
