#include "scene/ray_sphere.hpp"

#include <gtest/gtest.h>

namespace cb {
namespace {

PreparedRay ray(Vec3 o, Vec3 d) { return PreparedRay(Ray{o, 0.0f, d, kInf}); }

TEST(RaySphere, FrontSideSeesOnlyTheEntry) {
  float t = 0;
  ASSERT_TRUE(intersect_sphere({0, 0, 5}, 1, Side::front, ray({0, 0, 0}, {0, 0, 1}), 0, kInf, t));
  EXPECT_FLOAT_EQ(t, 4.0f);
  // From inside, an opaque (outside-visible) sphere is invisible.
  EXPECT_FALSE(intersect_sphere({0, 0, 0}, 1, Side::front, ray({0, 0, 0}, {0, 0, 1}), 0, kInf, t));
}

TEST(RaySphere, NegativeRadiusSeesOnlyTheInside) {
  float t = 0;
  ASSERT_TRUE(intersect_sphere({0, 0, 5}, 1, Side::back, ray({0, 0, 0}, {0, 0, 1}), 0, kInf, t));
  EXPECT_FLOAT_EQ(t, 6.0f);
  ASSERT_TRUE(intersect_sphere({0, 0, 0}, 1, Side::back, ray({0, 0, 0}, {1, 0, 0}), 0, kInf, t));
  EXPECT_FLOAT_EQ(t, 1.0f);
}

TEST(RaySphere, UnnormalisedDirectionScalesT) {
  float t = 0;
  ASSERT_TRUE(intersect_sphere({0, 0, 5}, 1, Side::both, ray({0, 0, 0}, {0, 0, 2}), 0, kInf, t));
  EXPECT_FLOAT_EQ(t, 2.0f);
}

TEST(RaySphere, SmallSphereFarAwayKeepsPrecision) {
  // distance / radius = 1e6: a naive b^2 - 4ac loses the discriminant entirely.
  float t = 0;
  const Vec3 c(0, 0, 1.0e4f);
  ASSERT_TRUE(intersect_sphere(c, 1e-2f, Side::front, ray({0, 0, 0}, {0, 0, 1}), 0, kInf, t));
  EXPECT_NEAR(t, 1.0e4f - 1e-2f, 1e-3f);
  ASSERT_TRUE(intersect_sphere(c, 1e-2f, Side::front, ray({0.009f, 0, 0}, {0, 0, 1}), 0, kInf, t));
  EXPECT_FALSE(intersect_sphere(c, 1e-2f, Side::front, ray({0.011f, 0, 0}, {0, 0, 1}), 0, kInf, t));
}

}  // namespace
}  // namespace cb
