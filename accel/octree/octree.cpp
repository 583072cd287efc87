// `octree` construction (midpoint or cost-chosen split planes, exact or bounding-box
// assignment, caps on nodes and references, the leaves' neighbour links), its figures and its
// registry entry.
#include "accel/octree/octree.hpp"

#include <algorithm>
#include <chrono>
#include <iterator>
#include <numeric>

#include "accel/common/cell_params.hpp"
#include "accel/common/memory_info.hpp"
#include "accel/common/param_checks.hpp"

namespace cb {
namespace {

struct OctreeBuilder {
  const PrimitiveSet& prims;
  Assign mode;
  bool cost_split;
  uint32_t leaf_size;
  int max_depth;
  uint64_t max_nodes, max_refs;
  float pad;
  std::vector<OctNode>& nodes;
  std::vector<OctLeaf>& leaves;
  std::vector<uint32_t>& ids;
  std::vector<uint32_t>& leaf_depth;

  static Box3 child_box(const Box3& b, Vec3 split, uint32_t bits) {
    Box3 c;
    for (int a = 0; a < 3; ++a) {
      const bool high = (bits >> a) & 1;
      c.lo[a] = high ? split[a] : b.lo[a];
      c.hi[a] = high ? b.hi[a] : split[a];
    }
    return c;
  }

  // Octree-R-like plane per axis: minimise SA(left)·N(left) + SA(right)·N(right) over 15
  // evenly spaced candidates, counting a primitive on each side its bounds reach; ties go to
  // the candidate nearest the centre, so a featureless node is split like Glassner's.
  Vec3 choose_split(const Box3& b, std::span<const uint32_t> list) const {
    Vec3 split = b.center();
    if (!cost_split) return split;
    const Vec3 ext = b.extent();
    std::vector<float> los(list.size()), his(list.size());
    for (int a = 0; a < 3; ++a) {
      if (!(ext[a] > 0.0f)) continue;
      for (std::size_t k = 0; k < list.size(); ++k) {
        los[k] = prims.bounds(list[k]).lo[a];
        his[k] = prims.bounds(list[k]).hi[a];
      }
      std::sort(los.begin(), los.end());
      std::sort(his.begin(), his.end());
      const double eb = ext[(a + 1) % 3], ec = ext[(a + 2) % 3];
      const auto area = [&](double e) { return 2.0 * (e * (eb + ec) + eb * ec); };
      double best = 0.0;
      bool have = false;
      for (int step = 0; step < 15; ++step) {  // 8, 7, 9, 6, 10, ...: outward from the centre
        const int i = 8 + ((step + 1) / 2) * (step % 2 ? -1 : 1);
        const float x = b.lo[a] + ext[a] * (float(i) / 16.0f);
        const double nl = double(std::upper_bound(los.begin(), los.end(), x) - los.begin());
        const double nr = double(his.end() - std::lower_bound(his.begin(), his.end(), x));
        const double cost = area(x - b.lo[a]) * nl + area(b.hi[a] - x) * nr;
        if (!have || cost < best) best = cost, split[a] = x, have = true;
      }
    }
    return split;
  }

  // References in lists not yet turned into leaves (each primitive of a node's list overlaps
  // at least one of its children, so leaves hold at least these): with the leaves made so far,
  // a lower bound on the final count, checked as each node splits instead of only at leaves.
  uint64_t waiting = 0;

  void check_refs() const {
    if (ids.size() + waiting > max_refs)
      throw UsageError("strategy 'octree': more than max_refs=" + std::to_string(max_refs) +
                       " leaf references; lower max_depth or raise max_refs");
  }

  void make_leaf(uint32_t n, std::span<const uint32_t> list, int depth) {
    check_refs();  // `list` is still counted in `waiting`: checked before it is copied
    nodes[n].child = kOctLeaf | uint32_t(leaves.size());
    leaves.push_back({uint32_t(ids.size()), uint32_t(list.size())});
    waiting -= list.size();
    ids.insert(ids.end(), list.begin(), list.end());
    leaf_depth.push_back(uint32_t(depth));
  }

  // The children's lists of a split (the padded exact or box overlap) and how many of the
  // primitives miss at least one child.
  std::size_t distribute(const Box3& box, Vec3 split, std::span<const uint32_t> list,
                         std::vector<uint32_t> (&child_lists)[8]) const {
    std::vector<uint8_t> in_children(list.size(), 0);
    for (uint32_t c = 0; c < 8; ++c) {
      child_lists[c].clear();
      const Box3 cb = padded(child_box(box, split, c), pad);
      for (std::size_t k = 0; k < list.size(); ++k)
        if (prim_box_overlap(prims, list[k], cb, mode, pad))
          child_lists[c].push_back(list[k]), ++in_children[k];
    }
    return std::size_t(std::count_if(in_children.begin(), in_children.end(),
                                     [](uint8_t k) { return k < 8; }));
  }

  // Whether two or more children are non-empty and every non-empty one lacks at most
  // leaf_size of the node's `count` primitives while holding more than leaf_size.
  bool copies_nearly_all(const std::vector<uint32_t> (&child_lists)[8], std::size_t count) const {
    std::size_t fewest = count, nonempty = 0;
    for (const auto& l : child_lists)
      if (!l.empty()) fewest = std::min(fewest, l.size()), ++nonempty;
    return nonempty > 1 && fewest > leaf_size && fewest + leaf_size >= count;
  }

  // Whether one child keeps every one of the node's `count` primitives while the children
  // together hold at least twice as many references as the node: rays through that child gain
  // nothing, and the copies in the others multiply level after level.
  bool one_keeps_all(const std::vector<uint32_t> (&child_lists)[8], std::size_t count) const {
    std::size_t most = 0, total = 0;
    for (const auto& l : child_lists) most = std::max(most, l.size()), total += l.size();
    return most == count && total >= 2 * count;
  }

  void build(uint32_t n, const Box3& box, int depth, std::vector<uint32_t> list) {
    // Children smaller than the padding of their boxes cannot separate anything: their padded
    // boxes nearly coincide (far from the origin the padding can exceed a small scene).
    if (list.size() <= leaf_size || depth >= max_depth || max_component(box.extent()) < 4.0f * pad)
      return make_leaf(n, list, depth);
    Vec3 split = choose_split(box, list);
    std::vector<uint32_t> child_lists[8];
    std::size_t separable = distribute(box, split, list, child_lists);
    // Off-centre planes can cut a pile of primitives in one spot so that several children each
    // hold nearly all of it, level after level, the references multiplying while nothing
    // separates: such a split falls back to the centre, where the rule below stops it.
    if (cost_split && copies_nearly_all(child_lists, list.size())) {
      split = box.center();
      separable = distribute(box, split, list, child_lists);
    }
    // A pile of primitives through one point (a crowd of triangles through the origin) stops
    // here, where splitting on would copy it towards max_refs.
    if (cost_split && one_keeps_all(child_lists, list.size()))
      return make_leaf(n, list, depth);
    // A split separates only the primitives that miss some child; those reaching all eight
    // would be in every leaf below. With no more than leaf_size separable ones left, splitting
    // further only multiplies references (with bounding boxes, a few large primitives over a
    // small scene made 8^max_depth leaves).
    if (separable <= leaf_size) return make_leaf(n, list, depth);
    if (nodes.size() + 8 > max_nodes)
      throw UsageError("strategy 'octree': more than max_nodes=" + std::to_string(max_nodes) +
                       " nodes; lower max_depth, raise leaf_size or raise max_nodes");
    const uint32_t first = uint32_t(nodes.size());
    nodes[n] = {split, first};
    nodes.resize(nodes.size() + 8);
    waiting -= list.size();
    for (const auto& l : child_lists) waiting += l.size();
    check_refs();
    list.clear();
    list.shrink_to_fit();
    for (uint32_t c = 0; c < 8; ++c)
      build(first + c, child_box(box, split, c), depth + 1, std::move(child_lists[c]));
  }
};

// The leaves' neighbour links under node `n` with box `box`: a child's faces inside the node
// link to its siblings, those on the node's boundary take the node's own links.
void link_neighbours(const std::vector<OctNode>& nodes, uint32_t n, const Box3& box,
                     const uint32_t (&across)[6], std::vector<OctLeafLinks>& links) {
  const OctNode& node = nodes[n];
  if (node.child & kOctLeaf) {
    OctLeafLinks& l = links[node.child & ~kOctLeaf];
    l.box = box;
    std::copy(std::begin(across), std::end(across), l.across);
    return;
  }
  for (uint32_t c = 0; c < 8; ++c) {
    uint32_t child[6];
    for (int a = 0; a < 3; ++a) {
      const bool high = (c >> a) & 1;
      const uint32_t sibling = node.child + (c ^ (1u << a));
      child[2 * a] = high ? sibling : across[2 * a];
      child[2 * a + 1] = high ? across[2 * a + 1] : sibling;
    }
    link_neighbours(nodes, node.child + c, OctreeBuilder::child_box(box, node.split, c), child,
                    links);
  }
}

OctTraversal parse_traversal(const std::string& name) {
  if (name == "point") return OctTraversal::point;
  if (name == "neighbour") return OctTraversal::neighbour;
  return OctTraversal::parametric;
}

}  // namespace

Octree::Octree(const PrimitiveSet& prims, const Params& params)
    : MailboxedStrategy(params.get<bool>("mailbox")),
      prims_(prims),
      params_(params.json()),
      traversal_(parse_traversal(params.get<std::string>("traversal"))) {
  const auto start = std::chrono::steady_clock::now();
  pad_ = overlap_pad(prims.scene_bounds());
  box_ = padded(prims.scene_bounds(), pad_);
  OctreeBuilder b{prims,
                  parse_assign(params.get<std::string>("assign")),
                  params.get<std::string>("split") == "cost",
                  uint32_t(int_param("octree", params, "leaf_size", 1, 1 << 20)),
                  int(int_param("octree", params, "max_depth", 0, 20)),
                  uint64_t(int_param("octree", params, "max_nodes", 1, int64_t(1) << 31)),
                  max_refs_param("octree", params),
                  pad_,
                  nodes_,
                  leaves_,
                  ids_,
                  leaf_depth_};
  if (prims.size() > 0) {
    std::vector<uint32_t> all(prims.size());
    std::iota(all.begin(), all.end(), 0u);
    nodes_.resize(1);
    b.waiting = all.size();
    b.build(0, box_, 0, std::move(all));
    if (traversal_ == OctTraversal::neighbour) {
      links_.resize(leaves_.size());
      const uint32_t none[6] = {kOctNoNeighbour, kOctNoNeighbour, kOctNoNeighbour,
                                kOctNoNeighbour, kOctNoNeighbour, kOctNoNeighbour};
      link_neighbours(nodes_, 0, box_, none, links_);
    }
  }
  build_ms_ = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
                  .count();
}

nlohmann::json Octree::info() const {
  uint32_t depth = 0, empty = 0;
  for (const uint32_t d : leaf_depth_) depth = std::max(depth, d);
  std::vector<uint64_t> histogram(depth + 1, 0);
  for (const uint32_t d : leaf_depth_) ++histogram[d];
  for (const OctLeaf& l : leaves_) empty += l.count == 0;
  const uint64_t structure = nodes_.size() * sizeof(OctNode) +
                            leaves_.size() * sizeof(OctLeaf) + links_.size() * sizeof(OctLeafLinks);
  const uint64_t bytes = structure + ids_.size() * sizeof(uint32_t);
  nlohmann::json info = cell_info({"octree", params_, nodes_.size(), bytes, depth, build_ms_,
                                   ids_.size(), prims_.size(), pad_});
  add_memory_info(info,
                  {structure, ids_.size() * sizeof(uint32_t), 0},
                  prims_.size());
  info.update({{"interior_nodes", nodes_.size() - leaves_.size()},
               {"leaves", leaves_.size()},
               {"empty_leaves", empty},
               {"leaf_depth_histogram", histogram}});
  return info;
}

StrategyEntry octree_entry() {
  return {"octree",
          "octree (Glassner 1984): midpoint or cost-chosen splits, parametric, point-location or "
          "neighbour-link traversal",
          {{"leaf_size", 8, "subdivide a node holding more than this many primitives"},
           {"max_depth", 10, "never subdivide below this depth (the root is depth 0)"},
           {"split", "cost",
            "split planes: the node's centre (Glassner) or a cost-based position per axis "
            "(Octree-R style)",
            {"midpoint", "cost"}},
           {"traversal", "parametric",
            "parametric (Revelles, Urena & Lastra 2000), point (Glassner: locate the next leaf "
            "from the root at every step) or neighbour (from the node across the exit face, by "
            "the leaves' links; 48 B more per leaf)",
            {"parametric", "point", "neighbour"}},
           assign_spec("node"),
           mailbox_spec(true),
           {"max_nodes", int64_t(1) << 24,
            "cap on nodes (16 B each); a build above it stops with an error"},
           max_refs_spec("leaf")},
          [](const PrimitiveSet& prims, const Params& params) {
            return std::make_unique<Octree>(prims, params);
          }};
}

}  // namespace cb
