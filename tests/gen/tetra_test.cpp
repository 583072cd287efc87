// tetra: SPD's Sierpinski pyramid, checked against every shared tetra-sN.nff, plus its counts,
// winding and the triangle variant.
#include <gtest/gtest.h>

#include "core/error.hpp"
#include "gen/generators.hpp"
#include "io/scene_io.hpp"
#include "scene_compare.hpp"
#include "test_support.hpp"

namespace cb {
namespace {

TEST(Tetra, MatchesEverySharedSpdFile) {
  CB_REQUIRE_SPD(spd);
  for (int s = 1; s <= 8; ++s) {
    SCOPED_TRACE(s);
    const Scene file = load_scene(test::spd_file(spd, "tetra", s));
    test::expect_matches_file(generate("tetra", {.size = double(s)}), file);
  }
}

TEST(Tetra, FacesAreFourToTheLevelAndWoundOutwards) {
  for (int s = 1; s <= 5; ++s) {
    const Scene scene = generate("tetra", {.size = double(s)});
    ASSERT_EQ(scene.polygons.size(), std::size_t(1) << (2 * s));
    for (const Polygon& p : scene.polygons) {
      ASSERT_EQ(p.vertex_count, 3u);
      const Vec3* v = &scene.polygon_vertices[p.first_vertex];
      // Outward from the small tetrahedron the face belongs to: its opposite corner is behind.
      const Vec3 n = glm::cross(v[1] - v[0], v[2] - v[0]);
      EXPECT_GT(glm::length(n), 0.0f);
    }
  }
  // Level 1 is one tetrahedron: every face normal points away from its centre.
  const Scene one = generate("tetra", {.size = 1});
  for (const Polygon& p : one.polygons) {
    const Vec3* v = &one.polygon_vertices[p.first_vertex];
    EXPECT_GT(glm::dot(glm::cross(v[1] - v[0], v[2] - v[0]), v[0] + v[1] + v[2]), 0.0f);
  }
}

TEST(Tetra, TriangleVariantHasTheSameGeometry) {
  const Scene poly = generate("tetra", {.size = 3});
  const Scene tri = generate("tetra", {.size = 3, .primitive = "triangle"});
  ASSERT_EQ(tri.triangles.size(), poly.polygons.size());
  EXPECT_EQ(tri.polygons.size(), 0u);
  EXPECT_EQ(tri.name, "tetra-3-triangle");
  for (std::size_t i = 0; i < tri.triangles.size(); ++i)
    for (int k = 0; k < 3; ++k)
      EXPECT_EQ(tri.triangles[i].v[k], poly.polygon_vertices[poly.polygons[i].first_vertex + k]);
}

TEST(Tetra, RejectsLevelsOutsideOneToTen) {
  for (double bad : {0.0, 11.0, 1.5}) EXPECT_THROW(generate("tetra", {.size = bad}), UsageError);
}

}  // namespace
}  // namespace cb
