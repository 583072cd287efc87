// The perfect splits' clipping: a triangle's part inside a box (exact where the arithmetic is),
// nothing for a box its bounding box reaches but the triangle does not, a single point for a
// triangle touching the box at a vertex; spheres by their bounding box; polygons by the union
// of their triangles' parts; and the events made from those bounds.
#include "accel/kdtree/kd_clip.hpp"

#include <gtest/gtest.h>

#include <algorithm>

#include "accel/kdtree/kd_events.hpp"
#include "scene/scene.hpp"

namespace cb {
namespace {

void expect_box(const Box3& got, Vec3 lo, Vec3 hi) {
  EXPECT_EQ(got.lo, lo) << got.lo.x << " " << got.lo.y << " " << got.lo.z;
  EXPECT_EQ(got.hi, hi) << got.hi.x << " " << got.hi.y << " " << got.hi.z;
}

TEST(KdClip, TriangleIsClippedToItsPartInsideTheBox) {
  const Vec3 a{0, 0, 0}, b{4, 0, 0}, c{0, 4, 0};
  Box3 out;
  ASSERT_TRUE(clip_triangle_bounds(a, b, c, Box3{{-1, -1, -1}, {5, 5, 1}}, out));
  expect_box(out, {0, 0, 0}, {4, 4, 0});  // wholly inside: its own bounds
  ASSERT_TRUE(clip_triangle_bounds(a, b, c, Box3{{1, 1, -1}, {5, 5, 1}}, out));
  expect_box(out, {1, 1, 0}, {3, 3, 0});  // the corner x, y >= 1 of x + y <= 4
  ASSERT_TRUE(clip_triangle_bounds(a, b, c, Box3{{-1, -1, -1}, {2, 0.5f, 1}}, out));
  expect_box(out, {0, 0, 0}, {2, 0.5f, 0});
  // The bounding box reaches [3, 5]^2, the triangle does not (3 + 3 > 4).
  EXPECT_FALSE(clip_triangle_bounds(a, b, c, Box3{{3, 3, -1}, {5, 5, 1}}, out));
  // Beside the box's z range.
  EXPECT_FALSE(clip_triangle_bounds(a, b, c, Box3{{0, 0, 0.5f}, {5, 5, 1}}, out));
}

TEST(KdClip, TriangleTouchingTheBoxAtAVertexClipsToThatPoint) {
  Box3 out;
  ASSERT_TRUE(clip_triangle_bounds({0, 0, 0}, {-1, 0, 0}, {0, -1, 0}, Box3{{0, 0, 0}, {1, 1, 1}},
                                   out));
  expect_box(out, {0, 0, 0}, {0, 0, 0});
  // Lying in a face of the box: its part in that face.
  ASSERT_TRUE(clip_triangle_bounds({-1, -1, 1}, {3, -1, 1}, {-1, 3, 1}, Box3{{0, 0, 0}, {1, 1, 1}},
                                   out));
  expect_box(out, {0, 0, 1}, {1, 1, 1});
}

TEST(KdClip, SpheresByTheirBoundsPolygonsByTheirTriangles) {
  Scene s;
  s.add_material(Material{});
  s.add(Sphere{{0, 0, 0}, 1.0f});
  // An L-shaped (concave) polygon in z = 0: the box over its notch gets only its arms' parts.
  const Vec3 l[6] = {{0, 0, 0}, {4, 0, 0}, {4, 1, 0}, {1, 1, 0}, {1, 4, 0}, {0, 4, 0}};
  s.add_polygon(l, 6, 0, Side::both);
  const PrimitiveSet p(s);
  Box3 out;
  ASSERT_TRUE(clipped_bounds(p, 0, Box3{{0.5f, 0.5f, 0.5f}, {2, 2, 2}}, out));
  // Conservative: the bounds (rounded outward), not the surface.
  expect_box(out, {0.5f, 0.5f, 0.5f}, p.bounds(0).hi);
  ASSERT_TRUE(clipped_bounds(p, 1, Box3{{0.5f, 0.5f, -1}, {3, 3, 1}}, out));
  expect_box(out, {0.5f, 0.5f, 0}, {3, 3, 0});
  EXPECT_FALSE(clipped_bounds(p, 1, Box3{{2, 2, -1}, {3, 3, 1}}, out));
}

TEST(KdClip, EventsAreStartsAndEndsOrOnePlanarEventPerAxis) {
  Scene s;
  s.add_material(Material{});
  Triangle t;
  t.v[0] = {0, 0, 2};
  t.v[1] = {4, 0, 2};
  t.v[2] = {0, 4, 2};
  s.add(t);
  const PrimitiveSet p(s);
  KdEventLists ev;
  ASSERT_TRUE(append_events(p, 0, Box3{{1, -1, -1}, {5, 5, 5}}, ev));
  ASSERT_EQ(ev[0].size(), 2u);
  ASSERT_EQ(ev[2].size(), 1u);
  EXPECT_EQ(ev[2][0].type(), KdEvent::planar);
  EXPECT_EQ(ev[2][0].pos, 2.0f);
  sort_events(ev);
  EXPECT_EQ(ev[0][0].type(), KdEvent::start);
  EXPECT_EQ(ev[0][0].pos, 1.0f);
  EXPECT_EQ(ev[0][1].type(), KdEvent::end);
  EXPECT_EQ(ev[0][1].pos, 4.0f);
  EXPECT_EQ(ev[1][1].pos, 3.0f);  // y <= 4 - x with x >= 1
  EXPECT_FALSE(append_events(p, 0, Box3{{3, 3, -1}, {5, 5, 5}}, ev));
  // At one position: ends, then planars, then starts (the sweep's order), then by primitive.
  std::vector<KdEvent> e = {{1.0f, 3, KdEvent::start}, {1.0f, 2, KdEvent::planar},
                            {1.0f, 5, KdEvent::end}, {0.5f, 9, KdEvent::start},
                            {1.0f, 1, KdEvent::end}};
  std::sort(e.begin(), e.end());
  const uint32_t order[] = {9, 1, 5, 2, 3};
  for (int i = 0; i < 5; ++i) EXPECT_EQ(e[i].prim(), order[i]) << i;
}

}  // namespace
}  // namespace cb
