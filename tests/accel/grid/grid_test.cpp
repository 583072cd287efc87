// `grid`: figures in info(), the early-acceptance scene, the DDA's step bound on hard rays, the
// mailbox's exact savings, determinism across threads, and the caps.
#include "accel/grid/grid.hpp"

#include <gtest/gtest.h>

#include <thread>

#include "one_spot.hpp"
#include "parity.hpp"
#include "spatial_cases.hpp"

namespace cb {
namespace {

using nlohmann::json;

std::unique_ptr<Strategy> grid(const PrimitiveSet& p, const json& params) {
  return make_strategy("grid", params, p);
}

TEST(Grid, InfoFigures) {
  const Scene s = test::random_scene(1, 500);
  const PrimitiveSet p(s);
  const json i = grid(p, {{"lambda", 4.0}})->info();
  for (const char* k : {"name", "params", "nodes", "bytes", "depth", "build_ms", "cells",
                        "resolution", "empty_cell_fraction", "mean_prims_per_nonempty_cell",
                        "max_prims_per_cell", "refs_per_prim", "clamped_to_max_cells"})
    EXPECT_TRUE(i.contains(k)) << k;
  EXPECT_EQ(i["name"], "grid");
  EXPECT_EQ(i["params"]["lambda"], 4.0);
  EXPECT_EQ(i["params"]["mailbox"], true);  // the default, filled in
  const auto res = i["resolution"].get<std::array<int, 3>>();
  const uint64_t cells = uint64_t(res[0]) * res[1] * res[2];
  EXPECT_EQ(i["cells"], cells);
  EXPECT_NEAR(double(cells), 4.0 * 500, 0.35 * 4.0 * 500);  // the λ·N rule, rounded per axis
  EXPECT_EQ(i["bytes"], (cells + 1 + i["references"].get<uint64_t>()) * 4);
  EXPECT_GE(i["refs_per_prim"].get<double>(), 1.0);  // every primitive is somewhere
  EXPECT_GT(i["empty_cell_fraction"].get<double>(), 0.0);
  EXPECT_LT(i["empty_cell_fraction"].get<double>(), 1.0);
  // Exact assignment holds fewer references than bounding boxes.
  const json b = grid(p, {{"lambda", 4.0}, {"assign", "bbox"}})->info();
  EXPECT_LT(i["references"].get<uint64_t>(), b["references"].get<uint64_t>());
}

TEST(Grid, EmptyCellsEnteredCountAsEmptyLeaves) {
  // Two small spheres at the ends of a row of 10 cells: a ray along the row enters all 10, of
  // which the 8 between the spheres hold nothing.
  Scene s;
  s.add_material(Material{});
  s.add(Sphere{{0.5f, 0.5f, 0.5f}, 0.2f});
  s.add(Sphere{{9.5f, 0.5f, 0.5f}, 0.2f});
  const PrimitiveSet p(s);
  for (const char* strategy : {"grid", "hybrid"}) {
    const json params = std::string(strategy) == "grid" ? json{{"resolution", {10, 1, 1}}}
                                                        : json{{"max_depth", 0}, {"resolution", {10, 1, 1}}};
    const auto g = make_strategy(strategy, params, p);
    Ray r;
    r.org = Vec3(-1.0f, 0.68f, 0.68f);  // inside the scene box, beside both spheres
    r.dir = Vec3(1.0f, 0.0f, 0.0f);
    Hit h;
    Counters c;
    EXPECT_FALSE(g->intersect(r, h, c)) << strategy;
    EXPECT_EQ(c[Counter::cell_step], 10u) << strategy;
    EXPECT_EQ(c[Counter::empty_leaf], 8u) << strategy;
    Counters any;
    EXPECT_FALSE(g->occluded(r, any)) << strategy;
    EXPECT_EQ(any[Counter::empty_leaf], 8u) << strategy;
  }
}

TEST(Grid, AcceptsAHitOnlyOnceTheWalkHasPassedIt) {
  const Scene s = test::early_hit_scene();
  const PrimitiveSet p(s);
  for (const json& base : {json{{"resolution", {20, 20, 20}}}, json{{"lambda", 4.0}},
                           json{{"resolution", {40, 1, 1}}}})
    for (bool mailbox : {false, true}) {
      json params = base;
      params["mailbox"] = mailbox;
      const auto g = grid(p, params);
      Hit h;
      Counters c;
      ASSERT_TRUE(g->intersect(test::early_hit_ray(), h, c));
      EXPECT_EQ(h.prim, 1u) << params.dump();
      EXPECT_NEAR(h.t, 14.6f, 1e-4f);
      // The scene really poses the trap: each sphere was tested once and both were hit, so the
      // big one was hit (beyond its cell) before the small one was found.
      if (mailbox && base.contains("resolution") && base["resolution"][1] == 20) {
        EXPECT_EQ(c[Counter::prim_sphere], 2u);
        EXPECT_EQ(c[Counter::hit_sphere], 2u);
      }
    }
}

TEST(Grid, EveryWalkStaysWithinItsStepBound) {
  const Scene s = test::random_scene(2, 300);
  const PrimitiveSet p(s);
  for (const json& params : {json{{"resolution", {8, 8, 8}}}, json{{"resolution", {1, 1, 1}}},
                             json{{"resolution", {97, 2, 31}}}, json{{"lambda", 16.0}}}) {
    const UniformGrid g(p, Params("grid", grid_entry().params, params));
    auto rays = test::plane_rays(g.geometry(), 3, 1400);
    const auto more = test::random_rays(s, 4, 1400);
    rays.insert(rays.end(), more.begin(), more.end());
    const uint64_t bound = g.geometry().max_cells_on_line();
    uint64_t most = 0;
    for (const Ray& r : rays) {
      Counters c;
      Hit h;
      g.intersect(r, h, c);
      most = std::max(most, c[Counter::cell_step]);
      Counters o;
      g.occluded(r, o);
      most = std::max(most, o[Counter::cell_step]);
    }
    EXPECT_LE(most, bound) << params.dump();
    EXPECT_GT(most, 0u);
  }
}

TEST(Grid, MailboxSavesExactlyTheRepeatedTests) {
  test::expect_mailbox_saves_exactly_the_repeated_tests("grid", {{"lambda", 8.0}}, Counter::cell_step);
}

TEST(Grid, CountsAreTheSameOnAnyNumberOfThreads) {
  const Scene s = test::random_scene(7, 400);
  const PrimitiveSet p(s);
  const auto g = grid(p, {{"mailbox", true}});
  const auto rays = test::random_rays(s, 8, 4000);
  std::vector<Hit> hits1(rays.size()), hits4(rays.size());
  Counters one;
  g->intersect(rays, hits1, one);
  Counters parts[4];
  std::vector<std::thread> threads;
  const std::size_t chunk = rays.size() / 4;
  for (int t = 0; t < 4; ++t)
    threads.emplace_back([&, t] {
      const std::span<const Ray> rs(rays.data() + t * chunk, chunk);
      g->intersect(rs, std::span<Hit>(hits4.data() + t * chunk, chunk), parts[t]);
    });
  for (auto& t : threads) t.join();
  Counters four;
  for (const Counters& c : parts) four += c;
  EXPECT_EQ(one, four);
  for (std::size_t i = 0; i < rays.size(); ++i) ASSERT_EQ(hits1[i].prim, hits4[i].prim);
}

TEST(Grid, CapsAndBadParametersAreErrorsNamingTheParameter) {
  const Scene s = test::random_scene(9, 200);
  const PrimitiveSet p(s);
  auto message = [&](const json& params) {
    try {
      grid(p, params);
    } catch (const UsageError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(message({{"resolution", {100, 100, 100}}, {"max_cells", 1000}}).find("max_cells"),
            std::string::npos);
  EXPECT_NE(message({{"resolution", {50, 50, 50}}, {"max_refs", 100}}).find("max_refs"),
            std::string::npos);
  EXPECT_NE(message({{"lambda", -1.0}}).find("lambda"), std::string::npos);
  EXPECT_NE(message({{"resolution", {0, 1, 1}}}).find("resolution"), std::string::npos);
  EXPECT_NE(message({{"resolution", {2, 2}}}).find("resolution"), std::string::npos);
  EXPECT_NE(message({{"cells", 3}}).find("cells"), std::string::npos);
  EXPECT_NE(message({{"assign", "loose"}}).find("assign"), std::string::npos);
  // The λ rule is clamped to the cap, and says so.
  const json i = grid(p, {{"lambda", 16.0}, {"max_cells", 500}})->info();
  EXPECT_TRUE(i["clamped_to_max_cells"].get<bool>());
  EXPECT_LE(i["cells"].get<uint64_t>(), 500u);
  EXPECT_GT(i["cells"].get<uint64_t>(), 250u);
}

TEST(Grid, EmptyAndFlatScenes) {
  Scene empty;
  empty.add_material(Material{});
  const PrimitiveSet pe(empty);
  Hit h;
  EXPECT_FALSE(grid(pe, nullptr)->intersect(Ray{}, h));
  // One polygon in z = 0: the flat axis gets one cell, rays across and in the plane work.
  Scene flat;
  flat.add_material(Material{});
  const Vec3 q[4] = {{-1, -1, 0}, {1, -1, 0}, {1, 1, 0}, {-1, 1, 0}};
  flat.add_polygon(q, 4, 0, Side::both);
  const PrimitiveSet pf(flat);
  const auto g = grid(pf, nullptr);
  EXPECT_EQ(g->info()["resolution"][2], 1);
  ASSERT_TRUE(g->intersect(Ray{{0.3f, 0.2f, 5}, 0, {0, 0, -1}, kInf}, h));
  EXPECT_EQ(h.t, 5.0f);
  EXPECT_TRUE(g->occluded(Ray{{0.3f, 0.2f, -5}, 0, {0.01f, 0, 1}, kInf}));
}

// 10^6 spheres in one spot: every sphere's surface crosses thousands of cells, so references
// explode. At the default caps the build must stop at max_refs at once, from the area lower
// bound counted before any cell is assigned (it used to take minutes of exact overlap tests),
// with the message naming the cap; a low cap stops it the same way.
TEST(Grid, OverlappingSpheresInOneSpotStopAtTheReferenceCapBeforeAssigning) {
  for (const nlohmann::json& params :
       {nlohmann::json::object(), nlohmann::json::object({{"max_refs", 1 << 20}})}) {
    try {
      make_strategy("grid", params, test::one_spot_spheres());
      FAIL() << "the build should have stopped at max_refs";
    } catch (const UsageError& e) {
      const std::string what = e.what();
      const std::string cap = params.empty() ? "max_refs=67108864" : "max_refs=1048576";
      EXPECT_EQ(what.rfind("strategy 'grid': more than " + cap + " cell references", 0), 0u)
          << what;
      EXPECT_NE(what.find("counted before assigning"), std::string::npos) << what;
    }
  }
}

}  // namespace
}  // namespace cb
