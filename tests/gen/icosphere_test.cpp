// icosphere: 20·4^s triangles forming a closed, outward-wound mesh with bit-identical shared
// vertices, all on the unit sphere; glass, hence two-sided; patch normals radial.
#include <gtest/gtest.h>

#include "closed_mesh.hpp"
#include "core/error.hpp"
#include "gen/generators.hpp"

namespace cb {
namespace {

TEST(Icosphere, IsClosedAtEveryLevel) {
  for (int level = 0; level <= 5; ++level) {
    const Scene s = generate("icosphere", {.size = double(level)});
    ASSERT_EQ(s.triangles.size(), 20u << (2 * level));
    EXPECT_EQ(test::closed_mesh_problem(s.triangles), "") << "level " << level;
  }
}

TEST(Icosphere, OnTheUnitSphereWoundOutwardsTwoSided) {
  const Scene s = generate("icosphere", {.size = 4});
  for (const Triangle& t : s.triangles) {
    for (const Vec3& v : t.v) EXPECT_NEAR(glm::length(v), 1.0f, 1e-6f);
    EXPECT_GT(glm::dot(glm::cross(t.v[1] - t.v[0], t.v[2] - t.v[0]), t.v[0]), 0.0f);
    EXPECT_EQ(t.side, Side::both);
    EXPECT_FALSE(t.has_normals);
  }
  EXPECT_GT(s.materials[s.triangles[0].material].kt, 0.0f);
}

TEST(Icosphere, PatchNormalsAreRadial) {
  const Scene s = generate("icosphere", {.size = 2, .primitive = "patch"});
  EXPECT_EQ(s.name, "icosphere-2-patch");
  for (const Triangle& t : s.triangles) {
    ASSERT_TRUE(t.has_normals);
    for (int k = 0; k < 3; ++k) {
      EXPECT_NEAR(glm::length(t.n[k]), 1.0f, 1e-6f);
      EXPECT_GT(glm::dot(t.n[k], t.v[k]), 0.99999f);
    }
  }
}

TEST(Icosphere, RejectsLevelsAboveNine) {
  EXPECT_THROW(generate("icosphere", {.size = 10}), UsageError);
  EXPECT_THROW(generate("icosphere", {.size = -1}), UsageError);
}

}  // namespace
}  // namespace cb
