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

// A hit exactly at tmax is in range (as for every primitive), so the caller can settle a tie in t
// with a primitive tested before by the lower id, in any order. The root is computed in double:
// the check must be on the float it returns, or roots that round down onto tmax are refused.
TEST(RayCone, HitAtExactlyTmaxIsInRange) {
  const ConeFrame f =
      make_cone_frame(Cone{{0.3f, -0.2f, 0}, 0.7f, {0.1f, 0.4f, 3}, 0.2f, 0, Side::front});
  int hits = 0;
  for (int i = 0; i < 400; ++i) {
    const float a = 0.013f * float(i), z = 0.3f + 0.006f * float(i);
    const Vec3 o(-4.0f + 0.01f * float(i % 7), 0.37f * float(i % 5) - 0.8f, z);
    const Vec3 target(0.25f + 0.1f * (a - std::floor(a)), -0.1f, 0.5f + 0.004f * float(i));
    const PreparedRay r = ray(o, target - o);
    float t = 0, again = 0;
    if (!intersect_cone(f, r, 0, kInf, t)) continue;
    ++hits;
    ASSERT_TRUE(intersect_cone(f, r, 0, t, again)) << "ray " << i << " t " << t;
    EXPECT_EQ(again, t);
    EXPECT_TRUE(intersect_cone(f, r, t, t, again)) << "ray " << i;
  }
  EXPECT_GT(hits, 300);
}

}  // namespace
}  // namespace cb
