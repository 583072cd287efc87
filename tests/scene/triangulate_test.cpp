#include "scene/triangulate.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace cb {
namespace {

double area(const std::vector<Vec3>& v, const std::vector<std::array<uint32_t, 3>>& tris) {
  double a = 0;
  for (const auto& t : tris) {
    const DVec3 p0(v[t[0]]), p1(v[t[1]]), p2(v[t[2]]);
    a += 0.5 * glm::dot(glm::cross(p1 - p0, p2 - p0), DVec3(0, 0, 1));
  }
  return a;
}

TEST(Triangulate, ConcaveStarKeepsAreaAndWinding) {
  // A 2n-pointed star in the z = 0 plane: half its vertices are reflex.
  std::vector<Vec3> v;
  const int n = 72;
  for (int i = 0; i < 2 * n; ++i) {
    const double a = M_PI * i / n, r = (i % 2) ? 1.0 : 0.8;
    v.push_back(Vec3(float(r * std::cos(a)), float(r * std::sin(a)), 0.0f));
  }
  const auto tris = triangulate_polygon(v);
  EXPECT_EQ(tris.size(), v.size() - 2);
  const double expected = 0.5 * glm::length(newell_normal(v));
  EXPECT_NEAR(area(v, tris), expected, 1e-5);  // positive: counter-clockwise kept
}

TEST(Triangulate, ZeroAreaPolygonGivesNoTriangles) {
  std::vector<Vec3> v = {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {3, 0, 0}};
  EXPECT_TRUE(triangulate_polygon(v).empty());
}

}  // namespace
}  // namespace cb
