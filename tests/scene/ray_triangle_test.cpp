#include "scene/ray_triangle.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <random>

namespace cb {
namespace {

PreparedRay ray(Vec3 o, Vec3 d) { return PreparedRay(Ray{o, 0.0f, d, kInf}); }

// d rounded to floats through memory the optimiser cannot see through: Debian's GCC 12.2 at -O2
// with AVX2 or AVX-512 was seen to keep using the unrounded doubles of floats narrowed in the
// same function (its SLP vectoriser), so a test's double reference would describe other
// vertices than the kernel gets.
Vec3 narrowed(const DVec3& d) {
  volatile float x = float(d.x), y = float(d.y), z = float(d.z);
  return Vec3(x, y, z);
}

TEST(RayTriangle, FrontFaceIsCounterClockwiseSeenFromTheRay) {
  // Normal (v1-v0)x(v2-v0) = -z: front seen from a ray travelling +z, for both signs of kz.
  const Vec3 v0(0, 0, 1), v1(0, 1, 1), v2(1, 0, 1);
  TriangleHit h;
  EXPECT_TRUE(
      intersect_triangle(v0, v1, v2, Side::front, ray({0.2f, 0.2f, 0}, {0, 0, 1}), 0, kInf, h));
  EXPECT_FLOAT_EQ(h.t, 1.0f);
  EXPECT_FALSE(
      intersect_triangle(v0, v1, v2, Side::back, ray({0.2f, 0.2f, 0}, {0, 0, 1}), 0, kInf, h));
  // From the other side the same triangle shows its back.
  EXPECT_FALSE(
      intersect_triangle(v0, v1, v2, Side::front, ray({0.2f, 0.2f, 2}, {0, 0, -1}), 0, kInf, h));
  EXPECT_TRUE(
      intersect_triangle(v0, v1, v2, Side::back, ray({0.2f, 0.2f, 2}, {0, 0, -1}), 0, kInf, h));
  EXPECT_TRUE(
      intersect_triangle(v0, v1, v2, Side::both, ray({0.2f, 0.2f, 2}, {0, 0, -1}), 0, kInf, h));
}

TEST(RayTriangle, BarycentricsWeightV1AndV2) {
  const Vec3 v0(0, 0, 0), v1(1, 0, 0), v2(0, 1, 0);
  TriangleHit h;
  ASSERT_TRUE(
      intersect_triangle(v0, v1, v2, Side::both, ray({0.25f, 0.5f, 1}, {0, 0, -1}), 0, kInf, h));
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

// fuzz_nff's find, in general: slivers with one vertex 10^4..10^9 up and two near the ground,
// seen from an origin far up next to them, aimed at points on and around the triangle. In
// float the sheared coordinates of the two low vertices are off by a few tenths, the
// triangle's whole width there; the kernel must still hit exactly where the triangle is.
// Reference: the orientations of the ray's line against the three edges (scalar triple
// products) in long double, where the float inputs' differences are exact; pairs closer to an
// edge than the reference can resolve are skipped. The line is the one the kernel tests: the
// float origin and the direction (sx, sy, 1) of the float shear constants, within 2^-23 of the
// ray's angle (which the box tests' 2^-16 relative margin in t covers).
TEST(RayTriangle, SliverWithAFarVertexIsHitWhereItIsFromAFarOrigin) {
  using LD = long double;
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  int hits = 0, misses = 0;
  for (int i = 0; i < 20000; ++i) {
    const auto random_point = [&] {  // one draw per statement: a fixed order on every compiler
      const double x = unit(rng), y = unit(rng);
      return DVec3(x, y, unit(rng));
    };
    const Vec3 v0 = narrowed(random_point()), v1 = narrowed(random_point());
    const double x2 = unit(rng), y2 = unit(rng);
    const Vec3 v2 = narrowed(DVec3(x2, y2, std::pow(10.0, 4.0 + 5.0 * unit(rng))));
    const float top = v2.z;
    // A point at weight w on v2 (height ~ w·top) and s across the two low vertices: inside
    // for s in [0, 1], up to ~0.2 of the width outside otherwise.
    const double w = 0.01 + 0.9 * unit(rng), s = -0.2 + 1.4 * unit(rng);
    const DVec3 target = (1.0 - w) * ((1.0 - s) * DVec3(v0) + s * DVec3(v1)) + w * DVec3(v2);
    const double ox = 4.0 * unit(rng) - 2.0, oy = 4.0 * unit(rng) - 2.0;
    const DVec3 offset(ox, oy, 6.0 * unit(rng) - 3.0);
    const Vec3 org = narrowed(target + offset);
    const Vec3 dir = narrowed(glm::normalize(target - DVec3(org)));
    const PreparedRay r = ray(org, dir);
    LD line[3];
    line[r.kx] = LD(r.sx), line[r.ky] = LD(r.sy), line[r.kz] = 1.0L;
    // The reference: on which side of each edge the line passes, and where it meets the plane.
    const auto sub = [](const Vec3& p, const Vec3& o) {
      return std::array<LD, 3>{LD(p.x) - LD(o.x), LD(p.y) - LD(o.y), LD(p.z) - LD(o.z)};
    };
    const auto side = [&](const Vec3& p, const Vec3& q, LD& scale) {
      const auto a = sub(p, org), b = sub(q, org);
      const LD c[3] = {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2],
                       a[0] * b[1] - a[1] * b[0]};
      scale = (std::fabs(a[0]) + std::fabs(a[1]) + std::fabs(a[2])) *
              (std::fabs(b[0]) + std::fabs(b[1]) + std::fabs(b[2]));
      return c[0] * line[0] + c[1] * line[1] + c[2] * line[2];
    };
    LD s0, s1, s2;
    const LD e0 = side(v1, v2, s0), e1 = side(v2, v0, s1), e2 = side(v0, v1, s2);
    const LD tol = 1e-15L;
    if (std::fabs(e0) <= tol * s0 || std::fabs(e1) <= tol * s1 || std::fabs(e2) <= tol * s2)
      continue;
    const bool inside = (e0 > 0) == (e1 > 0) && (e1 > 0) == (e2 > 0);
    TriangleHit h;
    const bool hit = intersect_triangle(v0, v1, v2, Side::both, r, 0.0f, kInf, h);
    ASSERT_EQ(hit, inside) << "case " << i << ": top " << top << " s " << s << " w " << w;
    if (hit) {
      const double t_plane = detail::plane_t(v0, v1, v2, r);
      EXPECT_NEAR(h.t, t_plane, 1e-4 * t_plane) << "case " << i;
    }
    (inside ? hits : misses) += 1;
  }
  // Both outcomes are common, so the comparison means something.
  EXPECT_GT(hits, 5000);
  EXPECT_GT(misses, 2000);
}

}  // namespace
}  // namespace cb
