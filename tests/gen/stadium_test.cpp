// stadium: the object's count follows the level, the room is five inward-facing polygons about
// 100 times the object's size, and the object sits on the floor in the middle.
#include <gtest/gtest.h>

#include "core/error.hpp"
#include "gen/generators.hpp"

namespace cb {
namespace {

Box3 object_bounds(const Scene& s) {
  Box3 b;
  for (uint32_t i = 0; i < s.primitive_count(); ++i)
    if (s.prims[i].type != PrimType::polygon) b.extend(s.bounds_of(i));
  return b;
}

TEST(Stadium, SphereflakeCountFollowsTheLevel) {
  std::size_t spheres = 1, layer = 1;
  for (int level = 1; level <= 4; ++level) {
    layer *= 9;
    spheres += layer;
    const Scene s = generate("stadium", {.size = double(level)});
    EXPECT_EQ(s.spheres.size(), spheres);
    EXPECT_EQ(s.polygons.size(), 5u);
  }
}

TEST(Stadium, TriangleObjectIsAnIcosphereOfLevelPlusTwo) {
  const Scene s = generate("stadium", {.size = 2, .primitive = "triangle"});
  EXPECT_EQ(s.triangles.size(), 20u * 256);
  EXPECT_EQ(s.polygons.size(), 5u);
  EXPECT_EQ(s.name, "stadium-2-triangle");
}

TEST(Stadium, RoomIsAHundredTimesTheObjectAndFacesIt) {
  for (const char* kind : {"sphere", "triangle"}) {
    const Scene s = generate("stadium", {.size = 2, .primitive = kind});
    const Box3 object = object_bounds(s), all = s.bounds();
    EXPECT_GE(max_component(all.extent()), 90.0f * max_component(object.extent())) << kind;
    EXPECT_NEAR(object.lo.z, -0.5f, 1e-5f) << kind;  // standing on the floor
    const Vec3 middle = object.center();
    for (const Polygon& p : s.polygons) {
      const Vec3* v = &s.polygon_vertices[p.first_vertex];
      const Vec3 n = glm::cross(v[1] - v[0], v[2] - v[1]);
      EXPECT_GT(glm::dot(n, middle - v[0]), 0.0f) << kind;
    }
  }
}

TEST(Stadium, RejectsLevelsOutsideOneToSeven) {
  for (double bad : {0.0, 8.0}) EXPECT_THROW(generate("stadium", {.size = bad}), UsageError);
}

}  // namespace
}  // namespace cb
