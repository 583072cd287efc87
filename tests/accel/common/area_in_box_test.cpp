// Areas inside a box (accel/common/area_in_box.hpp): exact for triangles and polygons, within
// the documented cell error for spheres and cones, against closed forms.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "accel/common/area_in_box.hpp"

namespace cb {
namespace {

constexpr double kPi = std::numbers::pi;

Box3 box(Vec3 lo, Vec3 hi) { return Box3{lo, hi}; }

TEST(AreaInBox, TriangleClippedExactly) {
  const Vec3 a(0, 0, 0), b(2, 0, 0), c(0, 2, 0);
  EXPECT_DOUBLE_EQ(triangle_area(a, b, c), 2.0);
  EXPECT_NEAR(triangle_area_in_box(a, b, c, box({-1, -1, -1}, {3, 3, 1})), 2.0, 1e-12);
  // x <= 1, y <= 1 is the unit square, all of it under the hypotenuse.
  EXPECT_NEAR(triangle_area_in_box(a, b, c, box({0, 0, -1}, {1, 1, 1})), 1.0, 1e-12);
  // x >= 1: the corner triangle (1,0), (2,0), (1,1).
  EXPECT_NEAR(triangle_area_in_box(a, b, c, box({1, -1, -1}, {3, 3, 1})), 0.5, 1e-12);
  // A box that holds only the triangle's plane between two of its vertices' heights.
  const Vec3 d(0, 0, 0), e(2, 0, 2), f(0, 2, 0);  // tilted: area 2 sqrt(2)
  EXPECT_NEAR(triangle_area_in_box(d, e, f, box({-1, -1, 1}, {3, 3, 3})),
              std::sqrt(2.0) * 0.5, 1e-12);  // x >= 1: a quarter of the triangle
  EXPECT_EQ(triangle_area_in_box(a, b, c, box({5, 5, 5}, {6, 6, 6})), 0.0);
}

TEST(AreaInBox, PolygonIsItsTriangles) {
  Scene s;
  const Vec3 square[4] = {{0, 0, 0}, {2, 0, 0}, {2, 2, 0}, {0, 2, 0}};
  s.add_polygon(square, 4, 0, Side::front);
  const PrimitiveSet p(s);
  EXPECT_NEAR(surface_area(p, 0), 4.0, 1e-12);
  EXPECT_NEAR(area_in_box(p, 0, box({0.5f, 0.5f, -1}, {1.5f, 3, 1})), 1.5, 1e-12);
}

TEST(AreaInBox, SphereWithinTheCellError) {
  Scene s;
  s.add(Sphere{{0, 0, 0}, 1.0f});
  const PrimitiveSet p(s);
  const double all = 4.0 * kPi;
  EXPECT_NEAR(surface_area(p, 0), all, 1e-9);
  EXPECT_NEAR(area_in_box(p, 0, box({-2, -2, -2}, {2, 2, 2})), all, 1e-9);
  // A zone of height h has area 2 pi h (Archimedes), whichever axis cuts it.
  const struct { Box3 b; double exact; } cuts[] = {
      {box({0, -2, -2}, {2, 2, 2}), 0.5 * all},
      {box({-2, -2, 0.5f}, {2, 2, 2}), 2.0 * kPi * 0.5},
      {box({0.3f, -2, -2}, {2, 2, 2}), 2.0 * kPi * 0.7},
      {box({-2, -0.45f, -2}, {2, 2, 2}), 2.0 * kPi * 1.45},
      {box({-2, -2, -0.2f}, {2, 2, 0.6f}), 2.0 * kPi * 0.8},
  };
  for (const auto& c : cuts)
    EXPECT_NEAR(area_in_box(p, 0, c.b), c.exact, 1e-3 * c.exact) << c.b.lo.x << c.b.lo.y << c.b.lo.z;
  // An octant: an eighth; a box about a point of the surface against a fine midpoint sum.
  EXPECT_NEAR(area_in_box(p, 0, box({0, 0, 0}, {2, 2, 2})), all / 8.0, 1e-3 * all / 8.0);
  const Box3 corner = box({0.3f, 0.2f, 0.1f}, {0.9f, 0.8f, 0.95f});
  double reference = 0.0;
  const int n = 2000;  // cells of equal area: equal steps in z and in the angle
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      const double z = -1.0 + (i + 0.5) * 2.0 / n, phi = (j + 0.5) * 2.0 * kPi / n;
      const double rho = std::sqrt(1.0 - z * z);
      reference += corner.contains(Vec3(float(rho * std::cos(phi)), float(rho * std::sin(phi)), float(z)));
    }
  reference *= all / (double(n) * n);
  EXPECT_NEAR(area_in_box(p, 0, corner), reference, 5e-3 * reference);
}

TEST(AreaInBox, ConeLateralSurface) {
  Scene s;
  s.add(Cone{{0, 0, 0}, 1.0f, {0, 0, 2}, 1.0f});    // cylinder: 2 pi r h = 4 pi
  s.add(Cone{{0, 0, 0}, 2.0f, {0, 0, 3}, 0.5f});    // frustum: pi (r0 + r1) slant
  const PrimitiveSet p(s);
  EXPECT_NEAR(surface_area(p, 0), 4.0 * kPi, 1e-5);
  const double slant = std::sqrt(9.0 + 1.5 * 1.5);
  EXPECT_NEAR(surface_area(p, 1), kPi * 2.5 * slant, 1e-5);
  // Halves along the axis and across it.
  EXPECT_NEAR(area_in_box(p, 0, box({-2, -2, 1}, {2, 2, 3})), 2.0 * kPi, 0.01 * 2.0 * kPi);
  EXPECT_NEAR(area_in_box(p, 0, box({0, -2, -1}, {2, 2, 3})), 2.0 * kPi, 0.01 * 2.0 * kPi);
  // The frustum below z = 1.5: radii 2 .. 1.25 over half the slant.
  const double lower = kPi * (2.0 + 1.25) * slant / 2.0;
  EXPECT_NEAR(area_in_box(p, 1, box({-3, -3, -1}, {3, 3, 1.5f})), lower, 0.01 * lower);
}

}  // namespace
}  // namespace cb
