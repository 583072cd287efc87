// cube-mesh: 12·s² triangles forming the closed surface of [-1,1]^3, outward-wound, with
// bit-identical shared vertices along edges and corners.
#include <gtest/gtest.h>

#include "closed_mesh.hpp"
#include "core/error.hpp"
#include "gen/generators.hpp"

namespace cb {
namespace {

TEST(CubeMesh, IsClosedForEverySubdivision) {
  for (int s : {1, 2, 3, 7, 20}) {
    const Scene scene = generate("cube-mesh", {.size = double(s)});
    ASSERT_EQ(scene.triangles.size(), 12u * s * s);
    EXPECT_EQ(test::closed_mesh_problem(scene.triangles), "") << s;
  }
}

TEST(CubeMesh, OnTheCubeWoundOutwards) {
  const Scene scene = generate("cube-mesh", {.size = 5});
  for (const Triangle& t : scene.triangles) {
    const Vec3 n = glm::cross(t.v[1] - t.v[0], t.v[2] - t.v[0]);
    const int axis = max_dimension(glm::abs(n));
    // The face lies on the plane |x_axis| = 1, and its normal points away from the centre.
    for (const Vec3& v : t.v) EXPECT_EQ(std::fabs(v[axis]), 1.0f);
    EXPECT_GT(n[axis] * t.v[0][axis], 0.0f);
    EXPECT_EQ(t.side, Side::both);
  }
}

TEST(CubeMesh, RejectsBadSubdivisions) {
  for (double bad : {0.0, 1001.0, 1.5})
    EXPECT_THROW(generate("cube-mesh", {.size = bad}), UsageError);
}

}  // namespace
}  // namespace cb
