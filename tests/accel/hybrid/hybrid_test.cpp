// `hybrid`: per-level figures in info(), the early-acceptance scene, depth 0 being exactly the
// uniform grid, the step bound over nested walks, the mailbox and the caps.
#include "accel/hybrid/hybrid.hpp"

#include <gtest/gtest.h>

#include "one_spot.hpp"
#include "parity.hpp"
#include "spatial_cases.hpp"

namespace cb {
namespace {

using nlohmann::json;

TEST(Hybrid, InfoShowsHowLevelsArePopulated) {
  const Scene s = test::spanning_scene(1);
  const PrimitiveSet p(s);
  const json i = make_strategy("hybrid", {{"threshold", 4}}, p)->info();
  for (const char* k : {"name", "params", "nodes", "bytes", "depth", "build_ms", "levels",
                        "grids", "refs_per_prim", "top_resolution"})
    EXPECT_TRUE(i.contains(k)) << k;
  ASSERT_GE(i["levels"].size(), 2u);
  EXPECT_EQ(i["levels"].size(), i["depth"].get<std::size_t>() + 1);
  uint64_t grids = 0, cells = 0, refs = 0;
  for (std::size_t l = 0; l < i["levels"].size(); ++l) {
    const json& lv = i["levels"][l];
    grids += lv["grids"].get<uint64_t>();
    cells += lv["cells"].get<uint64_t>();
    refs += lv["leaf_references"].get<uint64_t>();
    // Every subgrid cell of a level is one grid of the next.
    const json next_grids = l + 1 < i["levels"].size() ? i["levels"][l + 1]["grids"] : json(0);
    EXPECT_EQ(lv["subgrid_cells"], next_grids);
  }
  EXPECT_EQ(i["levels"][0]["grids"], 1);
  EXPECT_EQ(grids, i["grids"]);
  EXPECT_EQ(cells, i["nodes"]);
  EXPECT_EQ(refs, i["references"]);
  const json flat = make_strategy("hybrid", {{"max_depth", 0}}, p)->info();
  EXPECT_EQ(flat["levels"].size(), 1u);
}

TEST(Hybrid, DepthZeroIsExactlyTheUniformGrid) {
  const Scene s = test::random_scene(2, 300);
  const PrimitiveSet p(s);
  const auto h = make_strategy("hybrid", {{"lambda", 4.0}, {"max_depth", 0}}, p);
  const auto g = make_strategy("grid", {{"lambda", 4.0}}, p);
  EXPECT_EQ(h->info()["top_resolution"], g->info()["resolution"]);
  EXPECT_EQ(h->info()["references"], g->info()["references"]);
  for (const Ray& r : test::random_rays(s, 3, 1000)) {
    Counters a, b;
    Hit ha, hb;
    h->intersect(r, ha, a);
    g->intersect(r, hb, b);
    ASSERT_EQ(a, b);
  }
}

TEST(Hybrid, AcceptsAHitOnlyOnceTheWalkHasPassedIt) {
  const Scene s = test::early_hit_scene();
  const PrimitiveSet p(s);
  for (const json& params : {json{{"threshold", 1}}, json{{"resolution", {2, 2, 2}}, {"threshold", 0}},
                             json{{"level_resolution", {3}}, {"threshold", 1}}}) {
    const auto o = make_strategy("hybrid", params, p);
    Hit h;
    ASSERT_TRUE(o->intersect(test::early_hit_ray(), h));
    EXPECT_EQ(h.prim, 1u) << params.dump();
    EXPECT_NEAR(h.t, 14.6f, 1e-4f);
  }
}

TEST(Hybrid, NestedWalksStayWithinTheirBound) {
  const Scene s = test::spanning_scene(4);
  const PrimitiveSet p(s);
  const HybridGrids h(p, Params("hybrid", hybrid_entry().params, {{"threshold", 2}}));
  const uint64_t bound = h.max_cells_on_line();
  for (const Ray& r : test::random_rays(s, 5, 2000)) {
    Counters c;
    Hit hit;
    h.intersect(r, hit, c);
    ASSERT_LE(c[Counter::cell_step] + c[Counter::node], bound);
  }
}

TEST(Hybrid, MailboxSavesExactlyTheRepeatedTests) {
  test::expect_mailbox_saves_exactly_the_repeated_tests("hybrid", {{"threshold", 2}}, Counter::cell_step);
}

TEST(Hybrid, CapsAndBadParameters) {
  const Scene s = test::random_scene(9, 300);
  const PrimitiveSet p(s);
  auto message = [&](const json& params) {
    try {
      make_strategy("hybrid", params, p);
    } catch (const UsageError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(message({{"threshold", 0}, {"level_resolution", {8}}, {"max_cells", 5000}})
                .find("max_cells"),
            std::string::npos);
  EXPECT_NE(message({{"threshold", 0}, {"level_resolution", {8}}, {"max_refs", 2000}})
                .find("max_refs"),
            std::string::npos);
  EXPECT_NE(message({{"level_resolution", {0}}}).find("level_resolution"), std::string::npos);
  EXPECT_NE(message({{"sub_lambda", 0.0}}).find("sub_lambda"), std::string::npos);
  EXPECT_NE(message({{"leaf_size", 3}}).find("leaf_size"), std::string::npos);
}

// 10^6 spheres in one spot: every sphere's surface crosses thousands of cells, so references
// explode. At the default caps the build must stop at max_refs at once, from the area lower
// bound counted before any cell is assigned (it used to take minutes of exact overlap tests),
// with the message naming the cap; a low cap stops it the same way.
TEST(Hybrid, OverlappingSpheresInOneSpotStopAtTheReferenceCapBeforeAssigning) {
  for (const nlohmann::json& params :
       {nlohmann::json::object(), nlohmann::json::object({{"max_refs", 1 << 20}})}) {
    try {
      make_strategy("hybrid", params, test::one_spot_spheres());
      FAIL() << "the build should have stopped at max_refs";
    } catch (const UsageError& e) {
      const std::string what = e.what();
      const std::string cap = params.empty() ? "max_refs=67108864" : "max_refs=1048576";
      EXPECT_EQ(what.rfind("strategy 'hybrid': more than " + cap + " cell references", 0), 0u)
          << what;
      EXPECT_NE(what.find("counted before assigning"), std::string::npos) << what;
    }
  }
}

}  // namespace
}  // namespace cb
