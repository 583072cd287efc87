// `kdtree`: its parameters (each builder owns its own), their checks, the build and the
// registry entry.
#include "accel/kdtree/kdtree.hpp"

#include <algorithm>
#include <bit>
#include <chrono>
#include <cmath>

#include "accel/common/cell_params.hpp"
#include "accel/common/overlap.hpp"
#include "accel/common/param_checks.hpp"
#include "accel/kdtree/kd_build.hpp"
#include "scene/polygon_bvh.hpp"

namespace cb {
namespace {

// The usual depth of a kd-tree over n primitives, 8 + 1.3 floor(log2 n) rounded (pbrt's rule
// after Havran 2000), in integer and IEEE arithmetic only, so that it is the same everywhere.
int automatic_depth(uint32_t n) {
  const int log2n = std::bit_width(std::max<uint32_t>(n, 1)) - 1;
  return std::min(kKdMaxDepth, int(std::lround(8.0 + 1.3 * double(log2n))));
}

double builder_number(const Params& p, const std::string& builder, const std::string& name,
                      double lo, double hi, bool hi_open) {
  const double v = p.get<double>("builder", name);
  if (!(v >= lo) || !(hi_open ? v < hi : v <= hi))
    throw UsageError("strategy 'kdtree': parameter '" + builder + "." + name + "' must be in [" +
                     std::to_string(lo) + ", " + std::to_string(hi) + (hi_open ? ")" : "]") +
                     ", got " + std::to_string(v));
  return v;
}

SahCosts sah_costs(const Params& p) {
  SahCosts c;
  if (p.option("builder") != "sah") return c;  // the defaults, for the reported SAH cost
  c.traversal = builder_number(p, "sah", "traversal_cost", 0.0, 1e6, false);
  c.intersection = builder_number(p, "sah", "intersection_cost", 1e-6, 1e6, false);
  c.empty_bonus = builder_number(p, "sah", "empty_bonus", 0.0, 1.0, true);
  return c;
}

MedianSettings median_settings(const Params& p) {
  MedianSettings m;
  const int64_t leaf = p.get<int64_t>("builder", "leaf_size");
  if (leaf < 1 || leaf > (int64_t(1) << 20))
    throw UsageError("strategy 'kdtree': parameter 'median.leaf_size' must be in [1, 1048576], "
                     "got " + std::to_string(leaf));
  m.leaf_size = uint32_t(leaf);
  m.round_robin = p.get<std::string>("builder", "axis") == "round-robin";
  return m;
}

}  // namespace

KdTree::KdTree(const PrimitiveSet& prims, const Params& params)
    : MailboxedStrategy(params.get<bool>("mailbox")), prims_(prims), params_(params.json()) {
  const auto start = std::chrono::steady_clock::now();
  pad_ = overlap_pad(prims.scene_bounds());
  box_ = padded(prims.scene_bounds(), pad_);
  reach_ = 2.0f * pad_;
  clip_box_ = padded(box_, pad_);
  const int depth = int(int_param("kdtree", params, "max_depth", 0, kKdMaxDepth));
  max_depth_ = depth > 0 ? depth : automatic_depth(prims.size());
  const KdLimits limits{max_depth_,
                        uint64_t(int_param("kdtree", params, "max_nodes", 1, int64_t(kKdMaxNodes))),
                        max_refs_param("kdtree", params), pad_};
  const SahCosts costs = sah_costs(params);
  traversal_cost_ = costs.traversal;
  intersection_cost_ = costs.intersection;
  const bool median = params.option("builder") == "median";
  const MedianSettings m = median ? median_settings(params) : MedianSettings{};
  if (prims.size() > 0) {
    if (median) build_kd_median(prims, box_, m, limits, tree_);
    else build_kd_sah(prims, box_, costs, limits, tree_);
  }
  const std::string polygons = params.get<std::string>("polygons");
  lay_out_leaves(polygons == "triangles" ? 0
                 : polygons == "large"   ? kPolygonBvhMinTriangles
                                         : UINT32_MAX);
  build_ms_ = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
                  .count();
}

namespace {

// A split polygon with more triangles than this meeting a leaf is tested whole there: the
// fastest of 4 to 128 on gears-s4's eye, shadow and mirror rays together.
constexpr std::size_t kWholePolygonOver = 32;

// Each leaf's box, by leaf index.
std::vector<Box3> leaf_boxes(const KdTreeData& tree, const Box3& root) {
  std::vector<Box3> boxes(tree.leaves.size());
  if (tree.nodes.empty()) return boxes;
  std::vector<std::pair<uint32_t, Box3>> stack{{0u, root}};
  while (!stack.empty()) {
    const auto [n, box] = stack.back();
    stack.pop_back();
    const KdNode& node = tree.nodes[n];
    if (node.is_leaf()) {
      boxes[node.index()] = box;
      continue;
    }
    stack.push_back({n + 1, below_box(box, node.axis(), node.split)});
    stack.push_back({node.index(), above_box(box, node.axis(), node.split)});
  }
  return boxes;
}

}  // namespace

void KdTree::lay_out_leaves(uint32_t split_polygons_over) {
  // Item numbers: primitive i is item i; a split polygon's triangles follow, numbered once each
  // however many leaves refer to them (LeafItems copies each once).
  std::vector<BuildItem> items;
  std::vector<uint32_t> first_part;  // by primitive: its first triangle's item, if split
  const auto split = [&](uint32_t id) {
    return prims_.type(id) == PrimType::polygon &&
           prims_.polygon_triangles(id).size() > split_polygons_over;
  };
  for (uint32_t id = 0; id < prims_.size(); ++id) {
    if (!split(id)) continue;
    if (items.empty()) {
      items.reserve(prims_.size());
      for (uint32_t i = 0; i < prims_.size(); ++i) items.push_back({i, BuildItem::kWhole});
      first_part.assign(prims_.size(), 0);
    }
    first_part[id] = uint32_t(items.size());
    for (uint32_t k = 0; k < prims_.polygon_triangles(id).size(); ++k) items.push_back({id, k});
  }
  slots_ = tree_.leaves;
  if (items.empty()) {
    refs_ = tree_.ids;
  } else {
    // A split polygon's leaf refers to those of its triangles that meet the leaf's padded box
    // (the test that put the polygon there): a hit on the polygon is on one of them.
    const std::vector<Box3> boxes = leaf_boxes(tree_, box_);
    refs_.clear();
    refs_.reserve(tree_.ids.size());
    for (std::size_t l = 0; l < slots_.size(); ++l) {
      const KdLeaf built = tree_.leaves[l];
      const Box3 box = padded(boxes[l], pad_);
      slots_[l].begin = uint32_t(refs_.size());
      for (uint32_t k = built.begin; k < built.begin + built.count; ++k) {
        const uint32_t id = tree_.ids[k];
        if (!split(id)) {
          refs_.push_back(id);
          continue;
        }
        const auto tris = prims_.polygon_triangles(id);
        const std::size_t at = refs_.size();
        for (uint32_t part = 0; part < tris.size(); ++part)
          if (triangle_box_overlap(tris[part].v0, tris[part].v1, tris[part].v2, box))
            refs_.push_back(first_part[id] + part);
        // Many of them: the polygon's own test (walking its triangles' BVH) is then cheaper
        // than the triangles one by one, on shadow rays leaving the polygon above all.
        if (refs_.size() - at > kWholePolygonOver) refs_.resize(at), refs_.push_back(id);
      }
      slots_[l].count = uint32_t(refs_.size()) - slots_[l].begin;
    }
    items_ = LeafItems(prims_, items, refs_);
  }
  std::vector<LeafRange> leaves;
  leaves.reserve(slots_.size());
  for (KdLeaf& l : slots_) leaves.push_back({&l.begin, &l.count});
  LeafBlocks laid_out = block_leaves(prims_, items_, refs_, leaves);
  blocks_ = std::move(laid_out.blocks);
  block_slots_ = laid_out.block_slots;
  leaf_tris_ = std::move(laid_out.scalar);
  block_leaves_ = laid_out.block_leaves;
}

StrategyEntry kdtree_entry() {
  const std::vector<ParamOption> builders = {
      {"sah",
       "surface area heuristic over sorted event lists in O(N log N) with perfect splits (Wald & "
       "Havran 2006); a node stays a leaf when no plane beats its cost",
       {{"traversal_cost", 1.0, "cost of visiting an interior node (>= 0)"},
        {"intersection_cost", 1.5, "cost of one primitive test (> 0), relative to traversal_cost"},
        {"empty_bonus", 0.0,
         "a split with one empty side costs (1 - empty_bonus) times the estimate, in [0, 1) "
         "(Wald & Havran use 0.2, their lambda = 0.8)"}}},
      {"median",
       "spatial median of the node's box (Kaplan 1985), the baseline",
       {{"leaf_size", 4, "subdivide a node holding more than this many primitives"},
        {"axis", "longest", "split axis: the node's longest, or round robin by depth",
         {"longest", "round-robin"}}}}};
  return {"kdtree",
          "kd-tree: SAH with perfect splits or spatial median build, stack traversal front to back",
          {{"builder", "sah",
            "construction: a builder's name, or {\"name\": builder, its parameters...} (CLI: "
            "--param builder=median --param median.leaf_size=2)",
            {}, builders},
           {"max_depth", 0,
            "deepest leaf (the root is depth 0), at most 60; 0: 8 + 1.3 floor(log2 N), rounded "
            "(pbrt's rule after Havran)"},
           mailbox_spec(false),
           {"polygons", "large",
            "what a leaf refers to of a polygon it holds: the whole polygon, whose test walks its "
            "triangles (whole), or those of its triangles that meet the leaf's box, each tested "
            "on its own, unless more than 32 do (triangles; large: only polygons of more than 8 "
            "triangles, such as the 144-gon gear faces). The tree is the same; so is every hit. "
            "A split polygon's tests "
            "count as prim_triangle/hit_triangle, one per triangle tested, plus one prim_polygon "
            "when a hit on a shared edge is settled, as the bvh's",
            {"whole", "triangles", "large"}},
           {"max_nodes", int64_t(1) << 24,
            "cap on nodes (8 B each, plus 8 B per leaf); a build above it stops with an error"},
           max_refs_spec("leaf")},
          [](const PrimitiveSet& prims, const Params& params) {
            return std::make_unique<KdTree>(prims, params);
          }};
}

}  // namespace cb
