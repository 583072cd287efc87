// `kdtree`: figures in info(), the layout (depth-first nodes, the below child next), the
// resolved depth, the early-acceptance case with its premise checked on the tree, deterministic
// builds and counts, the same SAH tree from one thread as from two, the mailbox's exact
// savings, and the caps (at their exact bounds, also when built in parallel) and bad
// parameters.
#include "accel/kdtree/kdtree.hpp"

#include <gtest/gtest.h>
#include <tbb/task_arena.h>

#include <cmath>
#include <cstring>

#include "gen/generators.hpp"

#include "one_spot.hpp"
#include "parity.hpp"
#include "spatial_cases.hpp"

namespace cb {
namespace {

using nlohmann::json;

KdTree make_kd(const PrimitiveSet& p, const json& params) {
  return KdTree(p, Params("kdtree", kdtree_entry().params, params));
}

// The leaf holding point `x` (on a plane: the above side, as the traversal decides for a ray
// lying in it).
const KdLeaf& leaf_at(const KdTreeData& t, Vec3 x) {
  uint32_t n = 0;
  while (!t.nodes[n].is_leaf()) {
    const KdNode& node = t.nodes[n];
    n = x[node.axis()] >= node.split ? node.index() : n + 1;
  }
  return t.leaves[t.nodes[n].index()];
}

bool leaf_holds(const KdTreeData& t, const KdLeaf& l, uint32_t id) {
  for (uint32_t k = 0; k < l.count; ++k)
    if (t.ids[l.begin + k] == id) return true;
  return false;
}

TEST(KdTree, InfoFiguresAndLayout) {
  const Scene s = test::random_scene(1, 500);
  const PrimitiveSet p(s);
  for (const char* builder : {"sah", "median"}) {
    SCOPED_TRACE(builder);
    const KdTree kd = make_kd(p, {{"builder", builder}});
    const json i = kd.info();
    for (const char* k : {"name", "params", "nodes", "bytes", "depth", "build_ms", "leaves",
                          "empty_leaves", "leaf_depth_histogram", "refs_per_prim",
                          "interior_nodes", "max_depth", "sah_cost", "memory"})
      EXPECT_TRUE(i.contains(k)) << k;
    const uint64_t nodes = i["nodes"], leaves = i["leaves"], interior = i["interior_nodes"];
    EXPECT_EQ(nodes, 2 * interior + 1);
    EXPECT_EQ(nodes, interior + leaves);
    EXPECT_GT(interior, 10u);
    uint64_t sum = 0;
    for (const auto& n : i["leaf_depth_histogram"]) sum += n.get<uint64_t>();
    EXPECT_EQ(sum, leaves);
    // 8 + 1.3 floor(log2 500) = 18.4, rounded.
    EXPECT_EQ(i["max_depth"], 18);
    EXPECT_LE(i["depth"].get<int>(), 18);
    // Held: the tree as built (8-byte nodes and leaves, 4-byte ids) and its leaves laid out
    // for the tests (8-byte slots, the ids again with the blocks' padding and split polygons'
    // triangles, 160-byte blocks of four and 40-byte copies of the others' triangles).
    const json& m = i["memory"];
    const uint64_t refs = i["references"];
    EXPECT_EQ(m["nodes"], nodes * 8 + 2 * leaves * 8);
    EXPECT_GE(m["references"].get<uint64_t>(), 2 * refs * 4);
    const uint64_t laid_out = m["references"].get<uint64_t>() / 4 - refs;
    EXPECT_GE(m["primitive_copies"].get<uint64_t>(), laid_out * 40);
    EXPECT_EQ(i["bytes"], m["nodes"].get<uint64_t>() + m["references"].get<uint64_t>() +
                              m["primitive_copies"].get<uint64_t>());
    EXPECT_GE(i["references"].get<uint64_t>(), p.size());
    EXPECT_GT(i["sah_cost"].get<double>(), 0.0);
    // Depth first: every interior node's below child is the next node, its above child later.
    const KdTreeData& t = kd.tree();
    for (std::size_t n = 0; n < t.nodes.size(); ++n)
      if (!t.nodes[n].is_leaf()) {
        EXPECT_GT(t.nodes[n].index(), n + 1);
        EXPECT_LT(t.nodes[n].index(), t.nodes.size());
      }
    const json d = make_kd(p, {{"builder", builder}, {"max_depth", 3}}).info();
    EXPECT_EQ(d["depth"], 3);
    EXPECT_EQ(d["max_depth"], 3);
  }
}

// The SAH tree costs less than the median tree by its own measure.
TEST(KdTree, SahTreeCostsLessThanTheMedianTree) {
  const Scene s = test::random_scene(2, 800);
  const PrimitiveSet p(s);
  const double sah = make_kd(p, json::object()).info()["sah_cost"];
  const double median = make_kd(p, {{"builder", "median"}}).info()["sah_cost"];
  EXPECT_LT(sah, median);
}

// spatial_cases.hpp's early-hit scene (a big sphere B, id 0, seen from inside; a small one S,
// id 1, nearer along the ray) with a ring of small spheres around S, so that both builders put
// S in a leaf of its own region: the ray starts in a leaf holding B, which is hit far beyond
// it. Accepting that hit there is the classic bug; the premise is checked on the tree itself.
Scene ringed_early_hit_scene() {
  Scene s = test::early_hit_scene();
  for (int i = 0; i < 5; ++i)
    for (int k = 0; k < 8; ++k) {
      const float a = 0.785398f * float(k);
      s.add(Sphere{{4.2f + 0.4f * float(i), 0.7f * std::cos(a), 0.7f * std::sin(a)}, 0.1f});
    }
  return s;
}

TEST(KdTree, AcceptsAHitOnlyOnceTheWalkHasPassedIt) {
  const Scene s = ringed_early_hit_scene();
  const PrimitiveSet p(s);
  const Ray ray = test::early_hit_ray();
  for (const json& params : {json::object(), json{{"mailbox", true}},
                             json{{"builder", "median"}},
                             json{{"builder", {{"name", "median"}, {"leaf_size", 1}}}}}) {
    SCOPED_TRACE(params.dump());
    const KdTree kd = make_kd(p, params);
    const KdLeaf& first = leaf_at(kd.tree(), ray.org);
    ASSERT_TRUE(leaf_holds(kd.tree(), first, 0));
    ASSERT_FALSE(leaf_holds(kd.tree(), first, 1));
    Hit h;
    ASSERT_TRUE(kd.intersect(ray, h));
    EXPECT_EQ(h.prim, 1u);
    EXPECT_NEAR(h.t, 14.6f, 1e-4f);
  }
}

// A Sierpinski tetrahedron's triangles meet only at shared vertices and edges, and its SAH
// planes all go through vertices: with a primitive touching a plane kept on its own side, each
// triangle is in one leaf (the median builder's planes cut triangles, and it keeps touching
// ones on both sides). Answers stay brute force's: rays aimed at the vertices and edges on
// those planes.
TEST(KdTree, TrianglesTouchingASplitPlaneAreReferencedOnce) {
  const Scene s = generate("tetra", {4, 1, "triangle"});
  ASSERT_GT(s.triangles.size(), 100u);
  const PrimitiveSet p(s);
  const json sah = make_kd(p, json::object()).info();
  ASSERT_GT(sah["interior_nodes"].get<uint64_t>(), 100u);
  EXPECT_EQ(sah["references"].get<uint64_t>(), p.size());
  const json median = make_kd(p, {{"builder", "median"}}).info();
  EXPECT_GT(median["references"].get<uint64_t>(), 2 * p.size());
  std::vector<Ray> rays = test::camera_rays(s, 24, 24);
  const Vec3 eye = s.camera.from;
  for (const Triangle& t : s.triangles)
    for (const Vec3& target : {t.v[0], 0.5f * (t.v[0] + t.v[1]), t.v[1]})
      rays.push_back(Ray{eye, 0.0f, glm::normalize(target - eye), kInf});
  for (const json& params : {json::object(), json{{"mailbox", true}}})
    CB_EXPECT_PARITY(s, rays, "kdtree", params);
}

// The same input gives the same tree and, ray by ray, the same counts.
TEST(KdTree, BuildsAndCountsAreDeterministic) {
  const Scene s = test::spanning_scene(3);
  const PrimitiveSet p(s);
  for (const char* builder : {"sah", "median"}) {
    const KdTree a = make_kd(p, {{"builder", builder}}), b = make_kd(p, {{"builder", builder}});
    ASSERT_EQ(a.tree().nodes.size(), b.tree().nodes.size());
    for (std::size_t n = 0; n < a.tree().nodes.size(); ++n) {
      ASSERT_EQ(a.tree().nodes[n].bits, b.tree().nodes[n].bits);
      ASSERT_EQ(a.tree().nodes[n].split, b.tree().nodes[n].split);
    }
    ASSERT_EQ(a.tree().ids, b.tree().ids);
    uint64_t leaves = 0;
    for (const Ray& r : test::random_rays(s, 4, 1000)) {
      Counters ca, cb;
      Hit ha, hb;
      a.intersect(r, ha, ca);
      b.intersect(r, hb, cb);
      ASSERT_EQ(ca, cb);
      Counters oa, ob;
      ASSERT_EQ(a.occluded(r, oa), b.occluded(r, ob));
      ASSERT_EQ(oa, ob);
      leaves += ca[Counter::leaf];
      ASSERT_EQ(ca[Counter::bound_box] + ca[Counter::cell_step], 0u);
    }
    EXPECT_GT(leaves, 1000u) << builder;
  }
}

// A terrain big enough that the SAH builder splits its top nodes into parallel tasks.
const PrimitiveSet& parallel_terrain() {
  static const Scene scene = [] {
    GeneratorOptions o;
    o.size = 20000;
    return generate("terrain", o);
  }();
  static const PrimitiveSet prims(scene);
  return prims;
}

KdTreeData sah_tree_with(int threads, const PrimitiveSet& p, const json& params) {
  tbb::task_arena arena(threads);
  KdTreeData t;
  arena.execute([&] { t = make_kd(p, params).tree(); });
  return t;
}

void expect_same_tree(const KdTreeData& a, const KdTreeData& b) {
  ASSERT_EQ(a.nodes.size(), b.nodes.size());
  EXPECT_EQ(std::memcmp(a.nodes.data(), b.nodes.data(), a.nodes.size() * sizeof(KdNode)), 0);
  ASSERT_EQ(a.leaves.size(), b.leaves.size());
  EXPECT_EQ(std::memcmp(a.leaves.data(), b.leaves.data(), a.leaves.size() * sizeof(KdLeaf)), 0);
  EXPECT_EQ(a.ids, b.ids);
  EXPECT_EQ(a.leaf_depth, b.leaf_depth);
}

TEST(KdTree, SahTreeIsTheSameFromOneThreadAsFromTwo) {
  const PrimitiveSet& p = parallel_terrain();
  for (const json& params : {json::object(), json{{"sah.empty_bonus", 0.2}}}) {
    SCOPED_TRACE(params.dump());
    const KdTreeData one = sah_tree_with(1, p, params), two = sah_tree_with(2, p, params);
    EXPECT_GT(one.nodes.size(), 10000u);
    expect_same_tree(one, two);
  }
}

std::string build_error(const PrimitiveSet& p, const json& params);

// The caps mean what they mean in the serial build whatever the thread count: max_nodes bounds
// the nodes appended before each split (the split node's index + 1) plus its two children,
// max_refs the references written or waiting. So the tree fits exactly when max_nodes is its
// last split node's index + 3 and max_refs its reference count, and one less is refused.
TEST(KdTree, CapsHoldAtTheirExactBoundsWhenBuiltInParallel) {
  const PrimitiveSet& p = parallel_terrain();
  const KdTreeData t = sah_tree_with(2, p, json::object());
  uint64_t last_split = 0;
  for (std::size_t n = 0; n < t.nodes.size(); ++n)
    if (!t.nodes[n].is_leaf()) last_split = n;
  const uint64_t nodes = last_split + 3, refs = t.ids.size();
  tbb::task_arena arena(2);
  arena.execute([&] {
    expect_same_tree(make_kd(p, {{"max_nodes", nodes}, {"max_refs", refs}}).tree(), t);
    for (const uint64_t cap : {nodes - 1, nodes / 2, uint64_t(5)}) {
      const std::string what = build_error(p, {{"max_nodes", cap}});
      EXPECT_EQ(what.rfind("strategy 'kdtree': more than max_nodes=" + std::to_string(cap), 0), 0u)
          << what;
    }
    for (const uint64_t cap : {refs - 1, uint64_t(p.size()) + 10}) {
      const std::string what = build_error(p, {{"max_refs", cap}});
      EXPECT_EQ(what.rfind("strategy 'kdtree': more than max_refs=" + std::to_string(cap), 0), 0u)
          << what;
    }
  });
}

TEST(KdTree, MailboxSavesExactlyTheRepeatedTests) {
  test::expect_mailbox_saves_exactly_the_repeated_tests("kdtree", json::object(), Counter::leaf);
  test::expect_mailbox_saves_exactly_the_repeated_tests("kdtree", {{"builder", "median"}},
                                                        Counter::leaf);
}

std::string build_error(const PrimitiveSet& p, const json& params) {
  try {
    make_strategy("kdtree", params, p);
  } catch (const UsageError& e) {
    return e.what();
  }
  return "no error";
}

TEST(KdTree, CapsAndBadParameters) {
  const Scene s = test::random_scene(9, 300);
  const PrimitiveSet p(s);
  auto refused = [&](const json& params, const std::string& name) {
    const std::string what = build_error(p, params);
    EXPECT_NE(what.find(name), std::string::npos) << params.dump() << ": " << what;
    EXPECT_EQ(what.find('\n'), std::string::npos) << what;
  };
  refused({{"max_nodes", 50}}, "max_nodes=50");
  refused({{"max_refs", 200}}, "max_refs=200");
  refused({{"builder", "median"}, {"max_refs", 200}}, "max_refs=200");
  refused({{"max_depth", 61}}, "max_depth");
  refused({{"max_depth", -1}}, "max_depth");
  refused({{"max_nodes", 0}}, "max_nodes");
  refused({{"max_nodes", int64_t(1) << 31}}, "max_nodes");
  refused({{"builder", "surface"}}, "builder");
  refused({{"sah.empty_bonus", 1.0}}, "sah.empty_bonus");
  refused({{"sah.empty_bonus", -0.1}}, "sah.empty_bonus");
  refused({{"sah.intersection_cost", 0}}, "sah.intersection_cost");
  refused({{"sah.traversal_cost", -1}}, "sah.traversal_cost");
  refused({{"builder", "median"}, {"median.leaf_size", 0}}, "median.leaf_size");
  refused({{"builder", "median"}, {"median.axis", "diagonal"}}, "axis");
  refused({{"median.leaf_size", 2}}, "median.leaf_size");  // the builder is sah
  refused({{"leaf_size", 2}}, "leaf_size");
  refused({{"mailbox", 1}}, "mailbox");
  EXPECT_EQ(build_error(p, {{"max_nodes", 1 << 20}, {"sah.empty_bonus", 0.0}}), "no error");
}

// 10^6 spheres in one spot: no plane separates them, so the tree is one leaf; under a reference
// cap below 10^6 the build refuses before copying any list.
TEST(KdTree, OverlappingSpheresInOneSpotMakeOneLeafOrStopAtTheCap) {
  const auto kd = make_strategy("kdtree", nullptr, test::one_spot_spheres());
  EXPECT_EQ(kd->info()["leaves"], 1);
  EXPECT_EQ(kd->info()["depth"], 0);
  Hit h;
  EXPECT_TRUE(kd->intersect(Ray{{0, 0, -5}, 0.0f, {0, 0, 1}, kInf}, h));
  const std::string what = build_error(test::one_spot_spheres(), {{"max_refs", 1 << 19}});
  EXPECT_EQ(what.rfind("strategy 'kdtree': more than max_refs=524288 leaf references", 0), 0u)
      << what;
}

TEST(KdTree, EmptySceneHitsNothing) {
  Scene s;
  s.add_material(Material{});
  const PrimitiveSet p(s);
  for (const char* builder : {"sah", "median"}) {
    const auto kd = make_strategy("kdtree", {{"builder", builder}}, p);
    Hit h;
    EXPECT_FALSE(kd->intersect(Ray{}, h));
    EXPECT_FALSE(kd->occluded(Ray{}));
    EXPECT_EQ(kd->info()["nodes"], 0);
  }
}

}  // namespace
}  // namespace cb
