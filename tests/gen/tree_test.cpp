// tree: the count formula, the branching structure (every branch starts at a joint with the
// joint's radius and tapers), leaves only at the tips, everything above the ground and inside
// the camera's view, and the size range.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "core/error.hpp"
#include "gen/generators.hpp"

namespace cb {
namespace {

std::size_t per_kind(int depth) {
  std::size_t n = 0;
  for (std::size_t k = 0, p = 1; k <= std::size_t(depth); ++k, p *= 4) n += p;
  return n;
}

TEST(Tree, CountsFollowTheDepth) {
  for (int s = 0; s <= 6; ++s) {
    const Scene scene = generate("tree", {.size = double(s)});
    EXPECT_EQ(scene.cones.size(), per_kind(s)) << s;
    EXPECT_EQ(scene.spheres.size(), per_kind(s)) << s;
    EXPECT_EQ(scene.polygons.size(), 1u);
    EXPECT_EQ(scene.primitive_count(), 2 * per_kind(s) + 1);
    EXPECT_EQ(scene.name, "tree-" + std::to_string(s));
  }
  EXPECT_EQ(generate("tree", {.size = 6}).primitive_count(), 10923u);  // the documented figure
}

// Preorder after the ground: cone, then its tip sphere (a joint of the tip radius, or a larger
// leaf on a terminal branch), then its four children's subtrees.
TEST(Tree, BranchesGrowFromJointsAndTaper) {
  const int depth = 3;
  const Scene s = generate("tree", {.size = double(depth)});
  std::size_t leaves = 0, joints = 0;
  for (std::size_t i = 0; i < s.cones.size(); ++i) {
    const Cone& c = s.cones[i];
    const Sphere& end = s.spheres[i];  // cones and spheres alternate
    ASSERT_EQ(s.prims[1 + 2 * i].type, PrimType::cone);
    ASSERT_EQ(s.prims[2 + 2 * i].type, PrimType::sphere);
    EXPECT_LT(c.apex_radius, c.base_radius);
    EXPECT_GT(c.apex.z, c.base.z);  // every branch leans skywards
    EXPECT_EQ(end.center, c.apex);
    if (end.radius == c.apex_radius) {
      ++joints;
      // The next four cones at depth+1 below start here; the first is the next in preorder.
      const Cone& child = s.cones[i + 1];
      EXPECT_EQ(child.base, c.apex);
      EXPECT_EQ(child.base_radius, c.apex_radius);
    } else {
      ++leaves;
      EXPECT_GT(end.radius, 2 * c.apex_radius);
      EXPECT_EQ(s.materials[end.material].name, "leaf");
    }
  }
  EXPECT_EQ(leaves, 64u);  // 4^depth
  EXPECT_EQ(joints, per_kind(depth - 1));
}

TEST(Tree, StandsOnTheGroundInsideTheView) {
  const Scene s = generate("tree", {.size = 5});
  const Box3 ground = s.bounds_of(0);
  EXPECT_EQ(ground.lo.z, 0.0f);
  EXPECT_EQ(ground.hi.z, 0.0f);
  const Vec3 forward = glm::normalize(s.camera.at - s.camera.from);
  const float half_fov = std::cos(glm::radians(0.5f * s.camera.fov_deg) * 1.5f);
  for (uint32_t id = 1; id < s.primitive_count(); ++id) {
    const Box3 b = s.bounds_of(id);
    ASSERT_GE(b.lo.z, 0.0f) << id;
    ASSERT_TRUE(ground.lo.x <= b.lo.x && b.hi.x <= ground.hi.x) << id;
    ASSERT_TRUE(ground.lo.y <= b.lo.y && b.hi.y <= ground.hi.y) << id;
    // Within the view (with a margin for the corners of the image).
    EXPECT_GT(glm::dot(glm::normalize(b.center() - s.camera.from), forward), half_fov) << id;
  }
}

TEST(Tree, RejectsDepthsOutsideZeroToNine) {
  for (double bad : {-1.0, 10.0, 2.5}) EXPECT_THROW(generate("tree", {.size = bad}), UsageError);
  EXPECT_THROW(generate("tree", {.size = 2, .primitive = "triangle"}), UsageError);
}

}  // namespace
}  // namespace cb
