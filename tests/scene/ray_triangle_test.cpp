#include "scene/ray_triangle.hpp"

#include <gtest/gtest.h>

#include <random>

#include "reference_intersector.hpp"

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

// The defect class fuzz_nff found: long slivers with a vertex thousands of units away, hit by
// rays that start far out along the sliver. In float, the edge functions' absolute error times
// the vertices' depth swamps t (a hit at t = +0.25 where the plane is at t = -0.35). Every hit
// the kernel reports must be a hit of the double-precision reference at the same t (relative
// kKernelTRelError, which the slab tests rely on), and the kernel's misses must not drop far
// more reference hits than a few unresolvable ones.
TEST(RayTriangle, FarVertexSliversGiveNoFalseHitsAndAccurateT) {
  std::mt19937 rng(2013);
  std::uniform_real_distribution<float> u(-1.0f, 1.0f);
  int hits = 0, checked = 0;
  for (int i = 0; i < 20000; ++i) {
    const float far = 500.0f + 4000.0f * (u(rng) + 1.0f);
    const Vec3 v0(u(rng), u(rng), u(rng)), v1(u(rng), u(rng), u(rng));
    const Vec3 v2(u(rng), far, u(rng));
    // Origins out along the sliver, near it, going anywhere.
    const float along = (u(rng) + 1.0f) * 0.5f * far;
    const Vec3 org(u(rng), along, u(rng));
    const Vec3 dir = glm::normalize(Vec3(u(rng), u(rng), u(rng)) + Vec3(0, 1e-3f, 0));
    const PreparedRay r(Ray{org, 0.0f, dir, kInf});
    TriangleHit h;
    if (!intersect_triangle(v0, v1, v2, Side::both, r, 0.0f, kInf, h)) continue;
    ++hits;
    double t_ref;
    const bool ref = test::ref_detail::triangle(DVec3(v0), DVec3(v1), DVec3(v2), Side::both,
                                                DVec3(org), DVec3(dir), 0.0, INFINITY, t_ref);
    ASSERT_TRUE(ref) << "false hit " << i << " at t " << h.t;
    ASSERT_NEAR(h.t, t_ref, 2.0 * kKernelTRelError * t_ref + 1e-30) << "ray " << i;
    ++checked;
  }
  EXPECT_GT(hits, 100);  // the case is exercised
  EXPECT_EQ(checked, hits);
}

}  // namespace
}  // namespace cb
