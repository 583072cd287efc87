// `octree`: figures in info(), the early-acceptance scene, the three traversals visiting the
// same leaves (point location paying in interior nodes, neighbour links saving most of them),
// the mailbox's exact savings and the caps.
#include "accel/octree/octree.hpp"

#include <gtest/gtest.h>

#include "one_spot.hpp"
#include "parity.hpp"
#include "spatial_cases.hpp"

namespace cb {
namespace {

using nlohmann::json;

TEST(Octree, InfoFigures) {
  const Scene s = test::random_scene(1, 500);
  const PrimitiveSet p(s);
  const json i = make_strategy("octree", {{"leaf_size", 4}}, p)->info();
  for (const char* k : {"name", "params", "nodes", "bytes", "depth", "build_ms", "leaves",
                        "empty_leaves", "leaf_depth_histogram", "refs_per_prim", "interior_nodes"})
    EXPECT_TRUE(i.contains(k)) << k;
  EXPECT_EQ(i["params"]["traversal"], "parametric");
  const uint64_t nodes = i["nodes"], leaves = i["leaves"], interior = i["interior_nodes"];
  EXPECT_EQ(nodes, interior * 8 + 1);  // eight children per interior node
  EXPECT_EQ(nodes, interior + leaves);
  uint64_t sum = 0;
  for (const auto& n : i["leaf_depth_histogram"]) sum += n.get<uint64_t>();
  EXPECT_EQ(sum, leaves);
  EXPECT_EQ(i["leaf_depth_histogram"].size(), i["depth"].get<std::size_t>() + 1);
  EXPECT_LE(i["depth"].get<int>(), 10);
  EXPECT_GT(i["empty_leaves"].get<uint64_t>(), 0u);
  EXPECT_EQ(i["bytes"], nodes * 16 + leaves * 8 + i["references"].get<uint64_t>() * 4);
  const json d = make_strategy("octree", {{"leaf_size", 4}, {"max_depth", 2}}, p)->info();
  EXPECT_EQ(d["depth"], 2);
}

TEST(Octree, AcceptsAHitOnlyOnceTheWalkHasPassedIt) {
  const Scene s = test::early_hit_scene();
  const PrimitiveSet p(s);
  for (const char* traversal : {"parametric", "point", "neighbour"})
    for (const char* split : {"midpoint", "cost"}) {
      const auto o = make_strategy(
          "octree", {{"traversal", traversal}, {"split", split}, {"leaf_size", 1}}, p);
      Hit h;
      ASSERT_TRUE(o->intersect(test::early_hit_ray(), h));
      EXPECT_EQ(h.prim, 1u) << traversal << " " << split;
      EXPECT_NEAR(h.t, 14.6f, 1e-4f);
    }
}

TEST(Octree, PointLocationVisitsTheSameLeavesAtTheCostOfMoreNodes) {
  const Scene s = test::spanning_scene(3);
  const PrimitiveSet p(s);
  for (const char* split : {"midpoint", "cost"}) {
    const json base = {{"split", split}, {"leaf_size", 2}};
    json point = base;
    point["traversal"] = "point";
    const auto par = make_strategy("octree", base, p);
    const auto pt = make_strategy("octree", point, p);
    const uint64_t leaves = par->info()["leaves"];
    uint64_t nodes_par = 0, nodes_pt = 0;
    for (const Ray& r : test::random_rays(s, 4, 2000)) {
      Counters a, b;
      Hit ha, hb;
      par->intersect(r, ha, a);
      pt->intersect(r, hb, b);
      ASSERT_EQ(a[Counter::leaf], b[Counter::leaf]);
      ASSERT_EQ(a[Counter::empty_leaf], b[Counter::empty_leaf]);
      ASSERT_EQ(a.prim_tests(), b.prim_tests());
      ASSERT_LE(b[Counter::leaf], leaves);  // point location's loop bound is never reached
      ASSERT_GE(b[Counter::node], a[Counter::node]);
      nodes_par += a[Counter::node];
      nodes_pt += b[Counter::node];
    }
    EXPECT_GT(nodes_pt, nodes_par) << split;
  }
}

// Rays from random points, along the axes and through the midpoint octree's corners (exits
// through an edge or corner), on a scene of primitives spanning many leaves.
std::vector<Ray> neighbour_case_rays(const Scene& s) {
  std::vector<Ray> rays = test::random_rays(s, 5, 2000);
  const Box3 b = s.bounds();
  const Vec3 c = b.center(), e = b.extent();
  for (int i = 0; i < 200; ++i) {
    const float u = float(i) / 200.0f;
    Ray r;
    r.org = Vec3(b.lo.x - e.x, b.lo.y + e.y * u, c.z);
    r.dir = Vec3(1, 0, 0);
    rays.push_back(r);
    r.org = b.lo - e * 0.5f;
    r.dir = glm::normalize(Vec3(1.0f, 1.0f, 1.0f + 0.01f * float(i % 3)));
    rays.push_back(r);
    r.org = Vec3(c.x, c.y, b.hi.z + e.z);
    r.dir = glm::normalize(Vec3(u - 0.5f, 0.5f - u, -1.0f));
    rays.push_back(r);
  }
  return rays;
}

TEST(Octree, NeighbourLinksVisitTheSameLeavesAsPointLocationWithFewerNodes) {
  const Scene s = test::spanning_scene(3);
  const PrimitiveSet p(s);
  for (const char* split : {"midpoint", "cost"}) {
    const json base = {{"split", split}, {"leaf_size", 2}, {"traversal", "point"}};
    json links = base;
    links["traversal"] = "neighbour";
    const auto pt = make_strategy("octree", base, p);
    const auto nb = make_strategy("octree", links, p);
    uint64_t nodes_pt = 0, nodes_nb = 0;
    for (const Ray& r : neighbour_case_rays(s)) {
      Counters a, b;
      Hit ha, hb;
      ASSERT_EQ(pt->intersect(r, ha, a), nb->intersect(r, hb, b));
      ASSERT_EQ(ha.prim, hb.prim);
      ASSERT_EQ(ha.t, hb.t);
      ASSERT_EQ(a[Counter::leaf], b[Counter::leaf]);
      ASSERT_EQ(a[Counter::empty_leaf], b[Counter::empty_leaf]);
      ASSERT_EQ(a.prim_tests(), b.prim_tests());
      ASSERT_EQ(a[Counter::mailbox_skip], b[Counter::mailbox_skip]);
      ASSERT_LE(b[Counter::node], a[Counter::node]);
      ASSERT_EQ(pt->occluded(r), nb->occluded(r));
      nodes_pt += a[Counter::node];
      nodes_nb += b[Counter::node];
    }
    EXPECT_LT(nodes_nb * 2, nodes_pt) << split;  // most steps resume next to the last leaf
    const json info = nb->info(), plain = pt->info();
    EXPECT_EQ(info["bytes"].get<uint64_t>(),
              plain["bytes"].get<uint64_t>() + info["leaves"].get<uint64_t>() * 48);
  }
}

TEST(Octree, MailboxSavesExactlyTheRepeatedTests) {
  test::expect_mailbox_saves_exactly_the_repeated_tests("octree", {{"leaf_size", 2}}, Counter::leaf);
}

TEST(Octree, CostSplitMovesPlanesOffTheCentre) {
  // Octree-R's point: a cluster at one end of a long box is split near the cluster.
  Scene s;
  s.add_material(Material{});
  for (int k = 0; k < 40; ++k) s.add(Sphere{{0.05f * float(k % 5), 0.05f * float(k / 5), 0}, 0.02f});
  s.add(Sphere{{10, 0, 0}, 0.02f});
  const PrimitiveSet p(s);
  const Octree mid(p, Params("octree", octree_entry().params, {{"leaf_size", 4}, {"split", "midpoint"}}));
  const Octree cost(p, Params("octree", octree_entry().params, {{"leaf_size", 4}, {"split", "cost"}}));
  EXPECT_GT(mid.nodes()[0].split.x, 4.9f);
  EXPECT_LT(cost.nodes()[0].split.x, 4.0f);
  EXPECT_LT(cost.info()["depth"].get<int>(), mid.info()["depth"].get<int>());
}

TEST(Octree, CapsAndBadParameters) {
  const Scene s = test::random_scene(9, 300);
  const PrimitiveSet p(s);
  auto message = [&](const json& params) {
    try {
      make_strategy("octree", params, p);
    } catch (const UsageError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(message({{"leaf_size", 1}, {"max_depth", 12}, {"max_nodes", 1000}}).find("max_nodes"),
            std::string::npos);
  EXPECT_NE(message({{"leaf_size", 1}, {"max_refs", 100}}).find("max_refs"), std::string::npos);
  EXPECT_NE(message({{"max_depth", 40}}).find("max_depth"), std::string::npos);
  EXPECT_NE(message({{"leaf_size", 0}}).find("leaf_size"), std::string::npos);
  EXPECT_NE(message({{"traversal", "neighbor"}}).find("traversal"), std::string::npos);
  EXPECT_NE(message({{"resolution", {2, 2, 2}}}).find("resolution"), std::string::npos);
}

// 10^6 spheres in one spot: every octant holds every sphere, so the octree stops splitting at
// once (a single leaf) instead of multiplying references down to max_depth.
TEST(Octree, OverlappingSpheresInOneSpotMakeOneLeafWithinTheCaps) {
  const auto s = make_strategy("octree", nullptr, test::one_spot_spheres());
  const auto info = s->info();
  EXPECT_EQ(info["leaves"], 1);
  EXPECT_EQ(info["depth"], 0);
  Ray r;
  r.org = Vec3(0, 0, -5);
  Hit h;
  EXPECT_TRUE(s->intersect(r, h));
}

// The same scene under a reference cap below its 10^6 leaf references: the build refuses with
// the message naming the cap (before copying the leaf list), not an allocation failure.
TEST(Octree, OverlappingSpheresInOneSpotStopAtALowerReferenceCap) {
  try {
    make_strategy("octree", nlohmann::json{{"max_refs", 1 << 19}}, test::one_spot_spheres());
    FAIL() << "the build should have stopped at max_refs";
  } catch (const UsageError& e) {
    const std::string what = e.what();
    EXPECT_EQ(what.rfind("strategy 'octree': more than max_refs=524288 leaf references", 0), 0u)
        << what;
  }
}

}  // namespace
}  // namespace cb
