#include "scene/ray_cone.hpp"

#include <gtest/gtest.h>

namespace cb {
namespace {

PreparedRay ray(Vec3 o, Vec3 d) { return PreparedRay(Ray{o, 0.0f, d, kInf}); }

ConeFrame cylinder(Side side) {
  return make_cone_frame(Cone{{0, 0, 0}, 1.0f, {0, 0, 2}, 1.0f, 0, side});
}

TEST(RayCone, CylinderFromOutside) {
  float t = 0;
  ASSERT_TRUE(intersect_cone(cylinder(Side::front), ray({-5, 0, 1}, {1, 0, 0}), 0, kInf, t));
  EXPECT_NEAR(t, 4.0f, 1e-5f);
  ASSERT_TRUE(intersect_cone(cylinder(Side::back), ray({-5, 0, 1}, {1, 0, 0}), 0, kInf, t));
  EXPECT_NEAR(t, 6.0f, 1e-5f);
}

TEST(RayCone, OpenEndsLetRaysThrough) {
  float t = 0;
  EXPECT_FALSE(intersect_cone(cylinder(Side::both), ray({0, 0, -5}, {0, 0, 1}), 0, kInf, t));
  EXPECT_FALSE(intersect_cone(cylinder(Side::both), ray({-5, 0, 2.5f}, {1, 0, 0}), 0, kInf, t));
}

TEST(RayCone, TrueConeNarrowsToItsApex) {
  const ConeFrame f = make_cone_frame(Cone{{0, 0, 0}, 1.0f, {0, 0, 1}, 0.0f, 0, Side::front});
  float t = 0;
  // At height 0.5 the radius is 0.5.
  ASSERT_TRUE(intersect_cone(f, ray({-5, 0, 0.5f}, {1, 0, 0}), 0, kInf, t));
  EXPECT_NEAR(t, 4.5f, 1e-5f);
  // Above the apex there is nothing (the mirrored nappe is excluded).
  EXPECT_FALSE(intersect_cone(f, ray({-5, 0, 1.5f}, {1, 0, 0}), 0, kInf, t));
}

}  // namespace
}  // namespace cb
