// The quality metrics: each node's end-point overlap from a walk of the whole tree that skips
// the node's own subtree and every box that misses it, nodes in parallel, summed in node order
// so that the figure is the same on every run.
#include "accel/bvh/quality.hpp"

#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>

#include <vector>

#include "accel/common/area_in_box.hpp"
#include "accel/common/overlap.hpp"

namespace cb {
namespace {

// Build items are whole primitives or one triangle of a split polygon (BuildItem).
struct Items {
  const PrimitiveSet& prims;
  const std::vector<BuildItem>& items;

  std::size_t size() const { return items.empty() ? prims.size() : items.size(); }
  const TriangleData* part(uint32_t i) const {
    if (items.empty() || items[i].part == BuildItem::kWhole) return nullptr;
    return &prims.polygon_triangles(items[i].prim)[items[i].part];
  }
  uint32_t prim(uint32_t i) const { return items.empty() ? i : items[i].prim; }
  double area(uint32_t i) const {
    const TriangleData* t = part(i);
    return t ? triangle_area(t->v0, t->v1, t->v2) : surface_area(prims, prim(i));
  }
  double area_in(uint32_t i, const Box3& box) const {
    const TriangleData* t = part(i);
    return t ? triangle_area_in_box(t->v0, t->v1, t->v2, box) : area_in_box(prims, prim(i), box);
  }
};

// The nodes reachable from the root (a builder may leave unused ones in the vector).
std::vector<uint32_t> reachable(const BuildTree& tree) {
  std::vector<uint32_t> out, stack = {tree.root};
  while (!stack.empty()) {
    const uint32_t n = stack.back();
    stack.pop_back();
    out.push_back(n);
    if (!tree.nodes[n].leaf()) stack.push_back(tree.nodes[n].child[0]), stack.push_back(tree.nodes[n].child[1]);
  }
  return out;
}

struct Scratch {
  std::vector<uint32_t> mark;  // by item: the last node that claimed it
  std::vector<uint32_t> stack;
};

// The area inside node n's box of the items outside its subtree, each counted once.
double node_overlap(const BuildTree& tree, const Items& items, uint32_t n, Scratch& s) {
  const auto leaf_items = [&](const BuildNode& leaf) {
    return std::span<const uint32_t>(tree.prim_order.data() + leaf.first, leaf.count);
  };
  s.stack.assign(1, n);
  while (!s.stack.empty()) {  // the subtree's items are not overlap
    const BuildNode& m = tree.nodes[s.stack.back()];
    s.stack.pop_back();
    if (m.leaf()) {
      for (const uint32_t i : leaf_items(m)) s.mark[i] = n;
    } else {
      s.stack.push_back(m.child[0]), s.stack.push_back(m.child[1]);
    }
  }
  const Box3& box = tree.nodes[n].box;
  double area = 0.0;
  s.stack.assign(1, tree.root);
  while (!s.stack.empty()) {
    const uint32_t k = s.stack.back();
    s.stack.pop_back();
    const BuildNode& m = tree.nodes[k];
    if (k == n || !box_box_overlap(m.box, box)) continue;
    if (!m.leaf()) {
      s.stack.push_back(m.child[0]), s.stack.push_back(m.child[1]);
      continue;
    }
    for (const uint32_t i : leaf_items(m)) {
      if (s.mark[i] == n) continue;
      s.mark[i] = n;
      area += items.area_in(i, box);
    }
  }
  return area;
}

}  // namespace

TreeQuality tree_quality(const PrimitiveSet& prims, const BuildTree& tree, float traversal_cost,
                         float intersection_cost) {
  TreeQuality q;
  if (tree.nodes.empty()) return q;
  q.sah = sah_cost(tree, traversal_cost, intersection_cost);
  const Items items{prims, tree.items};
  const std::vector<uint32_t> nodes = reachable(tree);
  uint64_t refs = 0;
  for (const uint32_t n : nodes)
    if (tree.nodes[n].leaf()) ++q.leaves, refs += tree.nodes[n].count;
  q.mean_leaf_size = q.leaves > 0 ? double(refs) / double(q.leaves) : 0.0;

  double total_area = 0.0;
  for (uint32_t i = 0; i < items.size(); ++i) total_area += items.area(i);
  if (!(total_area > 0.0)) return q;

  std::vector<double> weighted(nodes.size());
  tbb::enumerable_thread_specific<Scratch> scratch(
      [&] { return Scratch{std::vector<uint32_t>(items.size(), UINT32_MAX), {}}; });
  tbb::parallel_for(std::size_t(0), nodes.size(), [&](std::size_t k) {
    const BuildNode& n = tree.nodes[nodes[k]];
    const double cost = n.leaf() ? double(intersection_cost) * n.count : double(traversal_cost);
    weighted[k] = cost * node_overlap(tree, items, nodes[k], scratch.local());
  });
  double sum = 0.0;
  for (const double w : weighted) sum += w;
  q.epo = sum / total_area;
  return q;
}

}  // namespace cb
