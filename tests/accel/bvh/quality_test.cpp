// The BVH quality metrics (accel/bvh/quality.hpp) on trees built by hand, whose end-point
// overlap is known in closed form, and on built trees, where it must not depend on threads.
#include <gtest/gtest.h>

#include <tbb/global_control.h>

#include "accel/bvh/quality.hpp"
#include "accel/common/area_in_box.hpp"
#include "gen/generators.hpp"
#include "accel/registry.hpp"

namespace cb {
namespace {

Triangle tri(Vec3 a, Vec3 b, Vec3 c) {
  Triangle t;
  t.v[0] = a, t.v[1] = b, t.v[2] = c;
  return t;
}

// A root over two leaves of one triangle each: `left` and `right` boxes as given.
BuildTree two_leaves(const Box3& left, const Box3& right) {
  BuildTree t;
  BuildNode root;
  root.box = merge(left, right);
  root.child[0] = 1, root.child[1] = 2;
  BuildNode l, r;
  l.box = left, l.first = 0, l.count = 1;
  r.box = right, r.first = 1, r.count = 1;
  t.nodes = {root, l, r};
  t.prim_order = {0, 1};
  return t;
}

TEST(BvhQuality, DisjointLeavesHaveNoOverlap) {
  Scene s;
  s.add(tri({0, 0, 0}, {1, 0, 0}, {0, 1, 0}));
  s.add(tri({2, 0, 0}, {3, 0, 0}, {2, 1, 0}));
  const PrimitiveSet p(s);
  const BuildTree t = two_leaves(p.bounds(0), p.bounds(1));
  const TreeQuality q = tree_quality(p, t, 1.0f, 1.0f);
  EXPECT_EQ(q.epo, 0.0);
  EXPECT_EQ(q.leaves, 2u);
  EXPECT_EQ(q.mean_leaf_size, 1.0);
  EXPECT_DOUBLE_EQ(q.sah, sah_cost(t, 1.0f, 1.0f));
}

TEST(BvhQuality, OverlapIsTheOtherLeafsAreaInsideWeightedByCost) {
  // Two unit right triangles in z = 0; the left leaf's box reaches over half of the right
  // triangle's legs: x in [1, 1.5] holds the part of the right triangle (1,0)-(2,0)-(1,1) with
  // x <= 1.5, area 0.5 - 0.125 = 0.375. The right leaf's box holds none of the left triangle
  // (it starts at x = 1, where the left triangle has one point).
  Scene s;
  s.add(tri({0, 0, 0}, {1, 0, 0}, {0, 1, 0}));
  s.add(tri({1, 0, 0}, {2, 0, 0}, {1, 1, 0}));
  const PrimitiveSet p(s);
  const Box3 left{{0, 0, 0}, {1.5f, 1, 0}};
  const BuildTree t = two_leaves(left, p.bounds(1));
  const float ct = 1.0f, ci = 2.0f;
  const TreeQuality q = tree_quality(p, t, ct, ci);
  // Leaf cost: ci x its one triangle; the root holds everything (no overlap).
  EXPECT_NEAR(q.epo, ci * 0.375 / (0.5 + 0.5), 1e-12);
  // Enlarge the right box over the left triangle too: x in [0.5, 2] holds the left triangle's
  // part with x >= 0.5, area 0.125.
  const BuildTree both = two_leaves(left, Box3{{0.5f, 0, 0}, {2, 1, 0}});
  EXPECT_NEAR(tree_quality(p, both, ct, ci).epo, ci * (0.375 + 0.125) / 1.0, 1e-12);
}

TEST(BvhQuality, InteriorNodesWeighByTraversalCost) {
  // A chain: root -> (inner over leaves 0, 1) and leaf 2, where the inner node's box is
  // widened over half of triangle 2 and its leaves are tight.
  Scene s;
  s.add(tri({0, 0, 0}, {1, 0, 0}, {0, 1, 0}));
  s.add(tri({0, 2, 0}, {1, 2, 0}, {0, 3, 0}));
  s.add(tri({4, 0, 0}, {6, 0, 0}, {4, 2, 0}));  // area 2; its part with x <= 5 has area 1.5
  const PrimitiveSet p(s);
  BuildTree t;
  BuildNode root, inner, l0, l1, l2;
  l0.box = p.bounds(0), l0.first = 0, l0.count = 1;
  l1.box = p.bounds(1), l1.first = 1, l1.count = 1;
  l2.box = p.bounds(2), l2.first = 2, l2.count = 1;
  inner.box = Box3{{0, 0, 0}, {5, 3, 0}};
  inner.child[0] = 3, inner.child[1] = 4;
  root.box = merge(inner.box, l2.box);
  root.child[0] = 1, root.child[1] = 2;
  t.nodes = {root, inner, l2, l0, l1};
  t.prim_order = {0, 1, 2};
  const TreeQuality q = tree_quality(p, t, 3.0f, 1.0f);
  EXPECT_NEAR(q.epo, 3.0 * 1.5 / (0.5 + 0.5 + 2.0), 1e-12);
  EXPECT_EQ(q.leaves, 3u);
}

TEST(BvhQuality, BuiltTreesGiveTheSameFiguresOnAnyThreadCount) {
  GeneratorOptions o;
  o.size = 3000;
  o.primitive = "triangle";
  const Scene scene = generate("clustered", o);
  const PrimitiveSet p(scene);
  const StrategyEntry& e = find_strategy("bvh");
  for (const char* builder : {"sah-binned", "median", "lbvh"}) {
    const Params params = params_of(e, {{"builder", builder}});
    nlohmann::json one, two;
    {
      tbb::global_control c(tbb::global_control::max_allowed_parallelism, 1);
      one = e.quality(p, params);
    }
    two = e.quality(p, params);
    EXPECT_EQ(one, two) << builder;
    EXPECT_GT(one["epo"].get<double>(), 0.0) << builder;
    // The SAH cost is the one the strategy's own info() reports.
    EXPECT_EQ(one["sah_cost"], make_strategy("bvh", {{"builder", builder}}, p)->info()["sah_cost"]);
  }
  // A worse tree by SAH has more overlap here too.
  const auto epo = [&](const char* b) {
    return e.quality(p, params_of(e, {{"builder", b}}))["epo"].get<double>();
  };
  EXPECT_LT(epo("sah-binned"), epo("median"));
}

}  // namespace
}  // namespace cb
