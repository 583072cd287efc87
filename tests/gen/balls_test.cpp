// balls: SPD's sphereflake, checked against every shared balls-sN.nff (counts, order, geometry,
// view, lights and materials), plus the count formula and the sphereflake's own invariants.
#include <gtest/gtest.h>

#include "core/error.hpp"
#include "gen/generator_kit.hpp"
#include "io/scene_io.hpp"
#include "scene_compare.hpp"
#include "test_support.hpp"

namespace cb {
namespace {

TEST(Balls, MatchesEverySharedSpdFile) {
  CB_REQUIRE_SPD(spd);
  for (int s = 1; s <= 5; ++s) {
    SCOPED_TRACE(s);
    const Scene file = load_scene(test::spd_file(spd, "balls", s));
    test::expect_matches_file(generate("balls", {.size = double(s)}), file);
  }
}

TEST(Balls, CountsFollowTheLevel) {
  std::size_t spheres = 1, layer = 1;
  for (int s = 1; s <= 4; ++s) {
    layer *= 9;
    spheres += layer;
    const Scene scene = generate("balls", {.size = double(s)});
    EXPECT_EQ(scene.spheres.size(), spheres);
    EXPECT_EQ(scene.polygons.size(), 1u);
    EXPECT_EQ(scene.primitive_count(), spheres + 1);
    EXPECT_EQ(scene.name, "balls-" + std::to_string(s));
  }
}

// Each child touches its parent from outside: |c_child - c_parent| = r_parent + r_child.
TEST(Balls, ChildrenTouchTheirParents) {
  Scene s;
  s.add_material(Material{});
  gen::add_sphereflake(s, DVec3(0.0), 0.5, 2, 0);
  ASSERT_EQ(s.spheres.size(), 91u);
  // Preorder: root, then per child: the child and its 9 children.
  for (int c = 0; c < 9; ++c) {
    const Sphere& child = s.spheres[1 + 10 * c];
    EXPECT_NEAR(glm::length(child.center - s.spheres[0].center), 0.5 + 0.5 / 3, 1e-6);
    for (int g = 1; g <= 9; ++g) {
      const Sphere& grandchild = s.spheres[1 + 10 * c + g];
      EXPECT_NEAR(grandchild.radius, 0.5f / 9, 1e-7);
      EXPECT_NEAR(glm::length(grandchild.center - child.center), child.radius * 4 / 3, 1e-6);
    }
  }
}

TEST(Balls, RejectsLevelsOutsideOneToSeven) {
  for (double bad : {0.0, 8.0, 2.5, -1.0})
    EXPECT_THROW(generate("balls", {.size = bad}), UsageError);
  try {
    generate("balls", {.size = 8});
  } catch (const UsageError& e) {
    EXPECT_NE(std::string(e.what()).find("from 1 to 7"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace cb
