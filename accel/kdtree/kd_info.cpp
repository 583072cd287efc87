// `kdtree` figures: the keys every cell strategy reports (nodes, bytes, depth, references,
// ...), the leaf counts and depth histogram, the resolved max_depth, and the tree's SAH cost.
#include <algorithm>

#include "accel/common/cell_params.hpp"
#include "accel/common/memory_info.hpp"
#include "accel/kdtree/kd_build.hpp"
#include "accel/kdtree/kdtree.hpp"

namespace cb {
namespace {

// The SAH cost of the finished tree: sum over interior nodes of P(node) * traversal, over leaves
// of P(leaf) * intersection * primitives, P being the surface area relative to the root's.
struct TreeCost {
  const KdTreeData& tree;
  double traversal, intersection, root_area;

  double of(uint32_t n, const Box3& box) const {
    const KdNode& node = tree.nodes[n];
    const double p = double(box.surface_area()) / root_area;
    if (node.is_leaf()) return p * intersection * double(tree.leaves[node.index()].count);
    const int a = node.axis();
    return p * traversal + of(n + 1, below_box(box, a, node.split)) +
           of(node.index(), above_box(box, a, node.split));
  }
};

}  // namespace

nlohmann::json KdTree::info() const {
  uint32_t depth = 0, empty = 0;
  for (const uint32_t d : tree_.leaf_depth) depth = std::max(depth, d);
  std::vector<uint64_t> histogram(depth + 1, 0);
  for (const uint32_t d : tree_.leaf_depth) ++histogram[d];
  for (const KdLeaf& l : tree_.leaves) empty += l.count == 0;
  const std::size_t node_bytes =
      tree_.nodes.size() * sizeof(KdNode) + tree_.leaves.size() * sizeof(KdLeaf);
  // Held: the tree as built and its leaves laid out for the tests (slots, padded references,
  // blocks and copies).
  const std::size_t layout_node_bytes = slots_.size() * sizeof(KdLeaf);
  const std::size_t ref_bytes = (tree_.ids.size() + refs_.size()) * sizeof(uint32_t);
  const std::size_t copy_bytes = items_.bytes() + blocks_.size() * sizeof(TriangleBlock) +
                                 leaf_tris_.size() * sizeof(LeafTriangle);
  const std::size_t bytes = node_bytes + layout_node_bytes + ref_bytes + copy_bytes;
  nlohmann::json info = cell_info({"kdtree", params_, tree_.nodes.size(), bytes, depth, build_ms_,
                                   tree_.ids.size(), prims_.size(), pad_});
  add_memory_info(info, {node_bytes + layout_node_bytes, ref_bytes, copy_bytes}, prims_.size());
  const double root_area = box_.surface_area();
  const double sah = tree_.nodes.empty() || !(root_area > 0.0)
                         ? 0.0
                         : TreeCost{tree_, traversal_cost_, intersection_cost_, root_area}.of(0, box_);
  info.update({{"interior_nodes", tree_.nodes.size() - tree_.leaves.size()},
               {"leaves", tree_.leaves.size()},
               {"empty_leaves", empty},
               {"leaf_depth_histogram", histogram},
               {"max_depth", max_depth_},
               {"leaf_test", blocks_.empty() ? "none (no leaf with two triangles, spheres or cones)"
                                             : V4::name},
               {"block_leaves", block_leaves_},
               {"split_polygon_triangles", items_.triangles()},
               {"sah_cost", sah}});
  return info;
}

}  // namespace cb
