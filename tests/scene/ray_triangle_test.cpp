#include "scene/ray_triangle.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace cb {
namespace {

PreparedRay ray(Vec3 o, Vec3 d) { return PreparedRay(Ray{o, 0.0f, d, kInf}); }

TEST(RayTriangle, FrontFaceIsCounterClockwiseSeenFromTheRay) {
  // Normal (v1-v0)x(v2-v0) = -z: front seen from a ray travelling +z, for both signs of kz.
  const Vec3 v0(0, 0, 1), v1(0, 1, 1), v2(1, 0, 1);
  TriangleHit h;
  EXPECT_TRUE(intersect_triangle(v0, v1, v2, Side::front, ray({0.2f, 0.2f, 0}, {0, 0, 1}), 0,
                                 kInf, h));
  EXPECT_FLOAT_EQ(h.t, 1.0f);
  EXPECT_FALSE(intersect_triangle(v0, v1, v2, Side::back, ray({0.2f, 0.2f, 0}, {0, 0, 1}), 0,
                                  kInf, h));
  // From the other side the same triangle shows its back.
  EXPECT_FALSE(intersect_triangle(v0, v1, v2, Side::front, ray({0.2f, 0.2f, 2}, {0, 0, -1}), 0,
                                  kInf, h));
  EXPECT_TRUE(intersect_triangle(v0, v1, v2, Side::back, ray({0.2f, 0.2f, 2}, {0, 0, -1}), 0,
                                 kInf, h));
  EXPECT_TRUE(intersect_triangle(v0, v1, v2, Side::both, ray({0.2f, 0.2f, 2}, {0, 0, -1}), 0,
                                 kInf, h));
}

TEST(RayTriangle, BarycentricsWeightV1AndV2) {
  const Vec3 v0(0, 0, 0), v1(1, 0, 0), v2(0, 1, 0);
  TriangleHit h;
  ASSERT_TRUE(intersect_triangle(v0, v1, v2, Side::both, ray({0.25f, 0.5f, 1}, {0, 0, -1}), 0,
                                 kInf, h));
  EXPECT_NEAR(h.u, 0.25f, 1e-6f);
  EXPECT_NEAR(h.v, 0.5f, 1e-6f);
  EXPECT_NEAR(h.t, 1.0f, 1e-6f);
}

// Far beyond the loaders' coordinate range the float edge functions overflow (to NaN where two
// infinite products cancel) and so can t. The kernel must then report a miss or a hit with
// finite t, u and v, never a NaN hit (brute force took one, fuzz_nff) or a hit at t = inf.
TEST(RayTriangle, OverflowGivesAMissOrAFiniteHitNeverNaNOrInfinity) {
  const PreparedRay r = ray({0.0268907547f, -9.91815758f, 5.60397707e+21f},
                            {-0.148510754f, -0.426691681f, -0.892120302f});
  const Vec3 c(-9.33e20f, -2.68e21f, 0);  // where the ray meets z = 0
  int hits = 0;
  for (float s : {1e18f, 1e19f, 1e20f, 1e21f}) {
    TriangleHit h{};
    if (!intersect_triangle(c + Vec3(-s, -s, 0), c + Vec3(s, -s, 0), c + Vec3(0, s, 0), Side::both,
                            r, 0, kInf, h))
      continue;
    ++hits;
    EXPECT_TRUE(std::isfinite(h.t) && std::isfinite(h.u) && std::isfinite(h.v))
        << "s " << s << ": t " << h.t << " u " << h.u << " v " << h.v;
    EXPECT_NEAR(h.t, 5.60397707e+21f / 0.892120302f, 1e-5f * h.t) << "s " << s;
  }
  EXPECT_GE(hits, 1) << "s = 1e18 overflows only t, which the plane recomputes";
}

TEST(RayTriangle, IntervalIsInclusiveAndRespected) {
  const Vec3 v0(-1, -1, 2), v1(1, -1, 2), v2(0, 1, 2);
  TriangleHit h;
  const auto r = ray({0, 0, 0}, {0, 0, 1});
  EXPECT_TRUE(intersect_triangle(v0, v1, v2, Side::both, r, 0, 2.0f, h));
  EXPECT_FALSE(intersect_triangle(v0, v1, v2, Side::both, r, 0, 1.999f, h));
  EXPECT_FALSE(intersect_triangle(v0, v1, v2, Side::both, r, 2.001f, kInf, h));
}

TEST(RayTriangle, SharedEdgeIsNeverMissedByBoth) {
  // A quad split along its diagonal; rays aimed exactly at points on the diagonal.
  const Vec3 a(0.1f, 0.3f, 5), b(3.7f, 0.2f, 5.5f), c(3.3f, 2.9f, 6), d(0.4f, 3.1f, 5.2f);
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> u(0.0f, 1.0f);
  int misses = 0;
  for (int i = 0; i < 20000; ++i) {
    const float s = u(rng);
    const Vec3 target = a + s * (c - a);
    const Vec3 org(u(rng) * 4 - 2, u(rng) * 4 - 2, -1.0f - u(rng));
    const PreparedRay r = ray(org, target - org);
    TriangleHit h;
    const bool h1 = intersect_triangle(a, b, c, Side::both, r, 0, kInf, h);
    const bool h2 = intersect_triangle(a, c, d, Side::both, r, 0, kInf, h);
    misses += !(h1 || h2);
  }
  EXPECT_EQ(misses, 0);
}

}  // namespace
}  // namespace cb
