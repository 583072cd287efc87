// The degenerate-input checks every loader shares: each accepts the ordinary case and names the
// problem of each degenerate one.
#include "io/scene_checks.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace cb {
namespace {

TEST(SceneChecks, Polygons) {
  std::vector<Vec3> tri = {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0)};
  EXPECT_EQ(polygon_problem(tri), nullptr);
  // Tiny but not zero area is fine: the triangulation accepts it too.
  EXPECT_EQ(polygon_problem(std::vector<Vec3>{Vec3(0), Vec3(1e-20f, 0, 0), Vec3(0, 1e-20f, 0)}), nullptr);
  EXPECT_STREQ(polygon_problem(std::vector<Vec3>(tri.begin(), tri.begin() + 2)),
               "polygon needs at least 3 vertices");
  EXPECT_STREQ(polygon_problem(std::vector<Vec3>{Vec3(0), Vec3(1), Vec3(2)}), "polygon has zero area");
  EXPECT_STREQ(polygon_problem(std::vector<Vec3>{Vec3(0), Vec3(kInf, 0, 0), Vec3(0, 1, 0)}),
               "polygon vertex is not finite");
  // The kernels' float range: the bound itself is accepted, the next float beyond it is not.
  EXPECT_EQ(polygon_problem(std::vector<Vec3>{Vec3(0), Vec3(kMaxCoordinate, 0, 0), Vec3(0, 1, 0)}),
            nullptr);
  const float beyond = std::nextafter(kMaxCoordinate, kInf);
  EXPECT_NE(polygon_problem(std::vector<Vec3>{Vec3(0), Vec3(0, -beyond, 0), Vec3(0, 0, 1)}), nullptr);
}

TEST(SceneChecks, SpheresAndCones) {
  EXPECT_EQ(sphere_problem(Vec3(0), 1e-30f), nullptr);
  EXPECT_NE(sphere_problem(Vec3(0), 0.0f), nullptr);
  EXPECT_NE(sphere_problem(Vec3(0), -1.0f), nullptr);
  EXPECT_NE(sphere_problem(Vec3(NAN), 1.0f), nullptr);
  EXPECT_NE(sphere_problem(Vec3(0), 1e19f), nullptr);
  EXPECT_NE(sphere_problem(Vec3(0, 0, -1e19f), 1.0f), nullptr);
  EXPECT_NE(cone_problem(Vec3(0), 1, Vec3(0, 0, 1e19f), 0), nullptr);
  EXPECT_EQ(cone_problem(Vec3(0), 1, Vec3(0, 0, 1), 0), nullptr);
  EXPECT_NE(cone_problem(Vec3(0), 1, Vec3(0), 0.5f), nullptr);
  EXPECT_NE(cone_problem(Vec3(0), 0, Vec3(0, 0, 1), 0), nullptr);
  EXPECT_NE(cone_problem(Vec3(0), -1, Vec3(0, 0, 1), 1), nullptr);
}

TEST(SceneChecks, MaterialsLightsCamera) {
  EXPECT_EQ(material_problem(Material{}), nullptr);
  Material glass;
  glass.kt = 0.5f;
  glass.ior = 0.0f;
  EXPECT_NE(material_problem(glass), nullptr);
  Material opaque;
  opaque.ior = 0.0f;  // meaningless when kt == 0: allowed
  EXPECT_EQ(material_problem(opaque), nullptr);
  EXPECT_EQ(point_light_problem(PointLight{}), nullptr);
  EXPECT_NE(point_light_problem(PointLight{Vec3(0), Vec3(-1), Vec3(0)}), nullptr);
  EXPECT_EQ(area_light_problem(AreaLight{}), nullptr);
  AreaLight ball;
  ball.shape = AreaShape::sphere;
  ball.radius = 0.0f;
  EXPECT_NE(area_light_problem(ball), nullptr);
  Camera c;
  EXPECT_EQ(camera_problem(c), nullptr);
  c.up = c.at - c.from;
  EXPECT_NE(camera_problem(c), nullptr);
  Camera far;
  far.from = Vec3(0.0268907547f, -9.91815758f, 5.60397707e+21f);  // fuzz_nff's camera
  EXPECT_NE(camera_problem(far), nullptr);
}

}  // namespace
}  // namespace cb
