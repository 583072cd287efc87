#include "accel/bvh/bvh.hpp"

#include <chrono>
#include <type_traits>

#include "accel/bvh/binary_bvh.hpp"
#include "accel/bvh/build/build_tree.hpp"
#include "accel/bvh/build/builder_params.hpp"
#include "accel/bvh/build/reinsert.hpp"
#include "accel/bvh/quality.hpp"
#include "accel/bvh/variants.hpp"
#include "accel/bvh/wide/traversal.hpp"
#include "accel/common/memory_info.hpp"

namespace cb {
namespace {

// What BvhVariants' "best" leaves are on wide nodes (binary nodes always test by id, ray by
// ray): SIMD leaf blocks, the fastest of the three layouts where measured (results/ahead), and
// packet leaves SIMD over the rays in AVX-512VL builds, where they were measured faster than
// ray by ray (results/packet_leaves), ray by ray elsewhere. Every choice gives the same answers
// and counts.
constexpr const char* kBestLeafTriangles = "simd";
#if defined(__AVX512F__) && defined(__AVX512VL__)
constexpr const char* kBestPacketLeaves = "simd";
#else
constexpr const char* kBestPacketLeaves = "rays";
#endif

using Clock = std::chrono::steady_clock;
double ms_since(Clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

struct Built {
  BuildTree tree;
  FlatBvh flat;
  LeafItems items;
  nlohmann::json info;
};

Built build(const std::string& name, const PrimitiveSet& prims, const Params& p,
            const BvhVariants& variants = {}) {
  BuildSettings s = build_settings(name, p);
  s.spatial_bound = variants.spatial_bound;
  s.binned_subtrees = variants.binned_subtrees;
  Built b;
  b.tree = build_tree(prims, s);
  nlohmann::json optimized;
  if (s.optimize == "reinsert") {
    const auto t0 = Clock::now();
    ReinsertSettings rs;
    rs.max_passes = s.optimize_passes;
    const ReinsertReport r = optimize_by_reinsertion(b.tree, s, rs);
    optimized = {{"sah_cost_before", r.sah_before},
                 {"passes", r.passes},
                 {"moves", r.moves},
                 {"ms", ms_since(t0)}};
  }
  b.flat = flatten(b.tree);
  b.items = LeafItems(prims, b.tree.items, b.flat.prims);
  b.info = {{"name", name},
            {"params", p.json()},
            {"build_items", b.tree.items.empty() ? prims.size() : b.tree.items.size()},
            {"split_triangles", b.items.triangles()},
            {"leaves", b.flat.leaves},
            {"depth", b.flat.depth},
            {"sah_cost", sah_cost(b.tree, s.traversal_cost, s.intersection_cost)}};
  if (!optimized.is_null()) b.info["optimize"] = optimized;
  if (s.builder == "sbvh")
    b.info["spatial_axes"] = {{"searched", b.tree.spatial_axes_searched},
                              {"skipped_by_bound", b.tree.spatial_axes_bounded}};
  if (s.builder == "sbvh") b.info["binned_subtrees"] = b.tree.binned_subtrees;
  return b;
}

// Bytes of the nodes, the leaf references and the split polygons' triangle copies.
template <class Node>
void layout_info(nlohmann::json& info, std::size_t nodes, std::size_t refs, const LeafItems& items,
                 std::size_t primitives) {
  info["nodes"] = nodes;
  info["bytes_per_node"] = sizeof(Node);
  info["references"] = refs;
  add_memory_info(info, {nodes * sizeof(Node), refs * sizeof(uint32_t), items.bytes()}, primitives);
}

// The lane sets a W-wide node test can use in this build, by the names of BvhVariants::lanes;
// "best" is DefaultLanes<W>. Unavailable ones are an error, never a silent fallback.
template <int W, class F>
std::unique_ptr<Strategy> with_lanes(const std::string& lanes, F&& make) {
  if (lanes == "best") return make.template operator()<DefaultLanes<W>>();
  if (lanes == "scalar") return make.template operator()<ScalarLanes<W>>();
  if constexpr (W == 4) {
#if defined(__SSE4_1__)
    if (lanes == "sse") return make.template operator()<SseLanes>();
#endif
  } else {
#if defined(__AVX2__)
    if (lanes == "avx2") return make.template operator()<Avx2Lanes>();
#endif
#if defined(__AVX512F__) && defined(__AVX512VL__)
    if (lanes == "avx512") return make.template operator()<Avx512Lanes>();
#endif
  }
  throw UsageError("bvh: lanes '" + lanes + "' is not available for width " +
                   std::to_string(W) + " in this build");
}

std::unique_ptr<Strategy> make_box_bvh(const PrimitiveSet& prims, const Params& p,
                                       const BvhVariants& v) {
  const auto t0 = Clock::now();
  const std::string& lanes = v.lanes;
  const std::string leaf_tris = v.leaf_triangles == "best" ? kBestLeafTriangles : v.leaf_triangles;
  const std::string packet_leaves = v.packet_leaves == "best" ? kBestPacketLeaves : v.packet_leaves;
  if (leaf_tris != "by-id" && leaf_tris != "inline" && leaf_tris != "simd")
    throw UsageError("bvh: unknown leaf_triangles variant '" + leaf_tris + "'");
  if (packet_leaves != "rays" && packet_leaves != "simd")
    throw UsageError("bvh: unknown packet_leaves variant '" + packet_leaves + "'");
  Built b = build("bvh", prims, p, v);
  const int width = p.get<int>("width");
  const std::string any_hit_order = p.get<std::string>("any_hit_order");
  const int packet = p.get<int>("packet");
  if (width == 4 || width == 8) {
    auto make = [&](auto wide) -> std::unique_ptr<Strategy> {
      using Node = typename decltype(wide.nodes)::value_type;
      layout_info<Node>(b.info, wide.nodes.size(), wide.prims.size(), b.items, prims.size());
      b.info["wide_depth"] = wide.depth;
      constexpr int W = sizeof(Node::child) / sizeof(uint32_t);
      return with_lanes<W>(lanes, [&]<class L>() -> std::unique_ptr<Strategy> {
        b.info["node_test"] = L::name;
        b.info["leaf_triangles"] = leaf_tris;  // the code's choices, for the record
        b.info["packet_leaves"] = packet_leaves;
        const LeafTriangleSource source = leaf_tris == "inline" ? LeafTriangleSource::inline_copy
                                          : leaf_tris == "simd" ? LeafTriangleSource::simd_blocks
                                                                : LeafTriangleSource::by_id;
        b.info["build_ms"] = ms_since(t0);
        return std::make_unique<WideBvhStrategy<W, L>>(prims, std::move(wide), std::move(b.items), source,
                                                       any_hit_order == "nearest", uint32_t(packet),
                                                       std::move(b.info), packet_leaves == "simd");
      });
    };
    return width == 4 ? make(collapse_to_wide<4>(b.flat)) : make(collapse_to_wide<8>(b.flat));
  }
  if (lanes != "best") throw UsageError("bvh: lanes applies to width 4 and 8 only");
  if (v.leaf_triangles != "best" && v.leaf_triangles != "by-id")
    throw UsageError("bvh: leaf_triangles applies to width 4 and 8 only");
  if (any_hit_order != "slot") throw UsageError("bvh: any_hit_order applies to width 4 and 8 only");
  if (packet != 1) throw UsageError("bvh: packet applies to width 4 and 8 only");
  if (v.packet_leaves != "best" && v.packet_leaves != "rays")
    throw UsageError("bvh: packet_leaves applies to width 4 and 8 only");
  layout_info<BvhNode>(b.info, b.flat.nodes.size(), b.flat.prims.size(), b.items, prims.size());
  b.info["build_ms"] = ms_since(t0);
  return std::make_unique<BinaryBvh<BoxBounds>>(prims, std::move(b.flat), std::move(b.items),
                                                BoxBounds{}, std::move(b.info));
}

std::unique_ptr<Strategy> make_sphere_bvh(const PrimitiveSet& prims, const Params& p) {
  const auto t0 = Clock::now();
  Built b = build("bvh-sphere", prims, p);
  SphereBounds bounds{node_spheres(b.flat, prims, b.items)};
  // A node is the flat box node (its offset and count; the box is not tested) and its sphere.
  b.info["nodes"] = b.flat.nodes.size();
  b.info["bytes_per_node"] = sizeof(BvhNode) + sizeof(BSphere);
  b.info["references"] = b.flat.prims.size();
  add_memory_info(b.info,
                  {b.flat.nodes.size() * sizeof(BvhNode) + bounds.spheres.size() * sizeof(BSphere),
                   b.flat.prims.size() * sizeof(uint32_t), b.items.bytes()},
                  prims.size());
  b.info["build_ms"] = ms_since(t0);
  return std::make_unique<BinaryBvh<SphereBounds>>(prims, std::move(b.flat), std::move(b.items),
                                                   std::move(bounds), std::move(b.info));
}

// The tree's quality metrics (accel/bvh/quality.hpp), from a build of its own.
nlohmann::json quality_of(const std::string& name, const PrimitiveSet& prims, const Params& p) {
  const BuildSettings s = build_settings(name, p);
  const TreeQuality q = tree_quality(prims, build(name, prims, p).tree, s.traversal_cost,
                                     s.intersection_cost);
  return {{"sah_cost", q.sah}, {"epo", q.epo}, {"leaves", q.leaves},
          {"mean_leaf_size", q.mean_leaf_size}};
}

}  // namespace

std::unique_ptr<Strategy> make_bvh(const PrimitiveSet& prims, const nlohmann::json& params,
                                   const BvhVariants& variants) {
  return make_box_bvh(prims, params_of(find_strategy("bvh"), params), variants);
}

std::unique_ptr<Strategy> make_bvh_variant(const PrimitiveSet& prims, nlohmann::json params) {
  BvhVariants v;
  const auto take = [&](const char* key, auto& into) {
    if (!params.is_object() || !params.contains(key)) return;
    using T = std::decay_t<decltype(into)>;
    const nlohmann::json& v = params[key];
    if (std::is_same_v<T, bool> ? !v.is_boolean() : !v.is_string())
      throw UsageError(std::string("bvh: variant '") + key + "' must be " +
                       (std::is_same_v<T, bool> ? "a boolean" : "a string"));
    into = v.get<T>();
    params.erase(key);
  };
  take("lanes", v.lanes);
  take("leaf_triangles", v.leaf_triangles);
  take("packet_leaves", v.packet_leaves);
  take("spatial_bound", v.spatial_bound);
  take("binned_subtrees", v.binned_subtrees);
  return make_bvh(prims, params, v);
}

StrategyEntry bvh_entry() {
  std::vector<ParamSpec> params = tree_params(0.5);
  params.push_back({"width", 8, "children per node; 4 and 8 use SIMD node tests", {2, 4, 8}});
  params.push_back({"any_hit_order", "slot",
                    "width 4/8, any-hit (shadow) queries: hit children visited in slot order, "
                    "unsorted, since the first occluder ends the query whatever its distance, or "
                    "nearest first as closest-hit queries are (nearest); same answers, other counts",
                    {"slot", "nearest"}});
  params.push_back({"packet", 1,
                    "width 4/8, batch queries (the harness; single-ray queries such as the "
                    "renderer's stay ray by ray): rays traversed together as one packet of that "
                    "many consecutive rays, SIMD over the rays per child box, leaves SIMD over the "
                    "rays in AVX-512VL builds and ray by ray in others, "
                    "a subtree entered by few of them (1; 4 for any-hit queries; 3 where the "
                    "rays' direction signs differ) by each ray alone (1: no packets). Same "
                    "answers; counts: node once per packet visit, bound_box per child box and "
                    "active ray, leaf and primitive tests per ray",
                    {1, 8, 16}});
  std::vector<RetiredParam> retired = tree_retired_params();
  for (const char* name : {"lanes", "leaf_triangles", "packet_leaves"})
    retired.push_back({name,
                       "is chosen by the code now: every choice gives the same answers and "
                       "counts, and the fastest is used"});
  StrategyEntry e{"bvh", "bounding-volume hierarchy of axis-aligned boxes (8-wide by default, or binary or 4-wide)",
                  params, [](const PrimitiveSet& prims, const Params& p) {
                    return make_box_bvh(prims, p, BvhVariants{});
                  }};
  e.retired = std::move(retired);
  e.quality = [](const PrimitiveSet& prims, const Params& p) { return quality_of("bvh", prims, p); };
  return e;
}

StrategyEntry bvh_sphere_entry() {
  StrategyEntry e{"bvh-sphere", "bounding-volume hierarchy of bounding spheres (binary)",
                  tree_params(1.0), make_sphere_bvh};
  e.retired = tree_retired_params();
  e.quality = [](const PrimitiveSet& prims, const Params& p) {
    return quality_of("bvh-sphere", prims, p);
  };
  return e;
}

}  // namespace cb
