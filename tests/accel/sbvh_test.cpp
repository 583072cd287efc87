// The spatial-split builder's tree quality and determinism.
#include <gtest/gtest.h>

#include <cstdio>

#include "bvh/build_tree.hpp"
#include "bvh/flat_bvh.hpp"
#include "gen/generators.hpp"
#include "same_tree.hpp"
#include "scene/primitive_set.hpp"

namespace cb {
namespace {

double sah_of(const PrimitiveSet& prims, const std::string& builder) {
  BuildSettings s;
  s.builder = builder;
  s.split_alpha = 0.0f;  // spatial splits tried at every node
  return sah_cost(build_tree(prims, s), s.traversal_cost, s.intersection_cost);
}

// Straws: long thin triangles in random directions (a fixed LCG), whose boxes are mostly
// empty and overlap heavily: the case spatial splits are for.
Scene straws() {
  Scene scene;
  scene.add_material(Material{});
  uint64_t state = 12345;
  auto uniform = [&state] {
    state = state * 6364136223846793005ull + 1442695040888963407ull;
    return float(state >> 40) / float(1u << 24);
  };
  for (int i = 0; i < 600; ++i) {
    const Vec3 p(uniform() * 10, uniform() * 10, uniform() * 10);
    const Vec3 d = glm::normalize(Vec3(uniform() - 0.5f, uniform() - 0.5f, uniform() - 0.5f) + 1e-3f);
    Triangle t;
    t.v[0] = p;
    t.v[1] = p + 12.0f * d;
    t.v[2] = p + 12.0f * d + Vec3(0.05f, 0.05f, 0.0f);
    scene.add(t);
  }
  return scene;
}

Scene generated(const std::string& name, double size, const std::string& prim = "") {
  GeneratorOptions o;
  o.size = size;
  if (!prim.empty()) o.primitive = prim;
  return generate(name, o);
}

// Every node that takes a spatial split keeps it only if its subtree is cheaper than the
// object-split subtree of the same references, so the SAH cost (same constants) can never be
// above binned SAH's, whatever the scene: a sphereflake on a ground polygon and a small object
// in a large room are the cases where the children-as-leaves estimate alone favours cutting
// the big primitives and loses. Relative slack 1e-12 only for the summation order.
TEST(Sbvh, SahCostIsNeverAboveBinnedSah) {
  const std::vector<std::pair<std::string, Scene>> scenes = {
      {"balls 2", generated("balls", 2)},
      {"stadium 1 triangles", generated("stadium", 1, "triangle")},
      {"uniform 3000 triangles", generated("uniform", 3000, "triangle")},
      {"terrain 4000", generated("terrain", 4000)},
      {"straws", straws()},
  };
  for (const auto& [name, scene] : scenes) {
    const PrimitiveSet prims(scene);
    const double binned = sah_of(prims, "sah-binned"), sbvh = sah_of(prims, "sbvh");
    EXPECT_LE(sbvh, binned * (1.0 + 1e-12)) << name;
    std::printf("%-24s sah-binned %.4f sbvh %.4f\n", name.c_str(), binned, sbvh);
    // The terrain's water polygon spans the whole scene: cutting it pays.
    if (name == "terrain 4000") {
      EXPECT_LT(sbvh, 0.98 * binned) << name;
    }
  }
}

using test::built_with;
using test::same_tree;

// Large enough (over 2^15 references at the root) that the bins are reduced in parallel
// chunks, and subtrees and the guard's pricing run as parallel tasks.
TEST(Sbvh, GivesTheSameTreeForAnyThreadCount) {
  const Scene scene = generated("terrain", 34000);
  const PrimitiveSet prims(scene);
  BuildSettings s;
  s.builder = "sbvh";
  const FlatBvh one = built_with(1, prims, s);
  EXPECT_GT(one.prims.size(), prims.size());  // spatial splits were taken
  EXPECT_TRUE(same_tree(one, built_with(3, prims, s)));
}

}  // namespace
}  // namespace cb
