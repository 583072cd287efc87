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
  build_ms_ = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
                  .count();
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
           mailbox_spec(true),
           {"max_nodes", int64_t(1) << 24,
            "cap on nodes (8 B each, plus 8 B per leaf); a build above it stops with an error"},
           max_refs_spec("leaf")},
          [](const PrimitiveSet& prims, const Params& params) {
            return std::make_unique<KdTree>(prims, params);
          }};
}

}  // namespace cb
