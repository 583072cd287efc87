// The shared part of uniform and clustered: the portable cube root, the occupancy-keeping
// radius, and the random primitives (palette materials, sides, non-degenerate triangles).
#include "gen/scatter.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace cb::gen {
namespace {

TEST(Scatter, PortableCbrtMatchesTheLibrary) {
  for (double a : {1e-9, 1e-4, 0.19, 1.0, 8.0, 27.0, 12345.678, 2e7}) {
    const double r = portable_cbrt(a);
    EXPECT_NEAR(r, std::cbrt(a), 4e-16 * std::cbrt(a)) << a;
  }
}

TEST(Scatter, RadiusKeepsTheOccupiedVolumeAtTenPercent) {
  for (std::size_t n : {1u, 10u, 1000u, 1000000u}) {
    const double r = scatter_radius(n);
    EXPECT_NEAR(double(n) * 4.0 / 3.0 * 3.14159265358979 * r * r * r / 8.0, 0.1, 1e-9) << n;
  }
  EXPECT_NEAR(scatter_radius(8000) * 2.0, scatter_radius(1000), 1e-12);
}

TEST(Scatter, AddsPaletteMaterialsWithTheirSides) {
  Scatter s("demo", {.size = 1, .primitive = "triangle"}, 2000);
  EXPECT_EQ(s.kind, ScatterKind::triangle);
  EXPECT_EQ(s.scene.materials.size(), 4u);
  SplitMix64 rng(5);
  for (int i = 0; i < 2000; ++i) s.add(rng, DVec3(0.0), 0.1);
  ASSERT_EQ(s.scene.triangles.size(), 2000u);
  int used[4] = {};
  for (const Triangle& t : s.scene.triangles) {
    ++used[t.material];
    EXPECT_EQ(t.side, s.scene.materials[t.material].kt > 0 ? Side::both : Side::front);
    const float area = 0.5f * glm::length(glm::cross(t.v[1] - t.v[0], t.v[2] - t.v[0]));
    EXPECT_GE(area, 0.02f * 1.299f * 0.01f * 0.999f);
    for (const Vec3& v : t.v) EXPECT_LE(glm::length(v), 0.1f * 1.0001f);
  }
  // 40/30/20/10 %
  EXPECT_NEAR(used[s.palette[0]], 800, 100);
  EXPECT_NEAR(used[s.palette[3]], 200, 60);
}

}  // namespace
}  // namespace cb::gen
