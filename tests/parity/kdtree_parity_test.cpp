// `kdtree` against brute force (closest id and t bit for bit, occlusion, counting and timing
// variants alike): both builders over depth, cost, leaf size and mailbox settings on random
// scenes of every primitive kind and on generated and SPD scenes, and the cases a naive
// kd-tree gets wrong: rays in and starting on split planes, coplanar triangles straddling a
// split, primitives that only touch a split plane, a flat scene, grazing rays.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include "accel/kdtree/kdtree.hpp"
#include "gen/generators.hpp"
#include "kd_cases.hpp"
#include "parity.hpp"
#include "scene/primitive_set.hpp"
#include "spatial_cases.hpp"
#include "spd_parity.hpp"
#include "test_support.hpp"

namespace cb::test {
namespace {

using nlohmann::json;

const std::vector<json>& settings() {
  static const std::vector<json> all = {
      json::object(),
      {{"max_depth", 3}},
      {{"max_depth", 30}},
      {{"sah.traversal_cost", 0.2}, {"sah.intersection_cost", 4.0}, {"sah.empty_bonus", 0.0}},
      {{"sah.empty_bonus", 0.9}, {"mailbox", true}},
      {{"builder", "median"}},
      {{"builder", {{"name", "median"}, {"leaf_size", 1}}}, {"max_depth", 10}},
      {{"builder", {{"name", "median"}, {"axis", "round-robin"}, {"leaf_size", 8}}},
       {"mailbox", true}},
      {{"polygons", "whole"}},
      {{"polygons", "triangles"}, {"mailbox", true}},
  };
  return all;
}

void expect_parity_all(const Scene& s, const std::vector<Ray>& rays) {
  for (const json& params : settings()) CB_EXPECT_PARITY(s, rays, "kdtree", params);
}

TEST(KdTreeParity, RandomScenesAcrossSettings) {
  const Scene s = random_scene(51, 300);
  expect_parity_all(s, random_rays(s, 52, 1500));
}

// The primitives of one kind of a random scene, with its materials and camera.
Scene only_kind(const Scene& src, PrimType kind) {
  Scene s;
  s.camera = src.camera;
  for (const Material& m : src.materials) s.add_material(m);
  if (kind == PrimType::sphere)
    for (const Sphere& x : src.spheres) s.add(x);
  if (kind == PrimType::triangle)
    for (const Triangle& x : src.triangles) s.add(x);
  if (kind == PrimType::cone)
    for (const Cone& x : src.cones) s.add(x);
  if (kind == PrimType::polygon)
    for (const Polygon& x : src.polygons)
      s.add_polygon(&src.polygon_vertices[x.first_vertex], x.vertex_count, x.material, x.side);
  return s;
}

TEST(KdTreeParity, RandomScenesOfEveryPrimitiveKind) {
  const Scene mixed = random_scene(53, 1200);
  for (PrimType kind : {PrimType::sphere, PrimType::triangle, PrimType::polygon, PrimType::cone}) {
    SCOPED_TRACE(int(kind));
    const Scene s = only_kind(mixed, kind);
    ASSERT_GT(s.primitive_count(), 100u);
    auto rays = random_rays(s, 54, 800);
    const auto eye = camera_rays(s, 16, 16);
    rays.insert(rays.end(), eye.begin(), eye.end());
    for (const json& params : {json::object(), json{{"builder", "median"}}})
      CB_EXPECT_PARITY(s, rays, "kdtree", params);
  }
}

TEST(KdTreeParity, GeneratedScenes) {
  const std::pair<const char*, double> scenes[] = {{"tetra", 4},     {"balls", 2},
                                                   {"terrain", 2000}, {"tree", 3},
                                                   {"stadium", 2},    {"clustered", 600},
                                                   {"cube-mesh", 6},  {"icosphere", 3}};
  for (auto [name, size] : scenes) {
    SCOPED_TRACE(name);
    const Scene s = generate(name, {size, 55, ""});
    auto rays = camera_rays(s, 24, 24);
    const auto more = random_rays(s, 56, 600);
    rays.insert(rays.end(), more.begin(), more.end());
    for (const json& params : {json::object(), json{{"builder", "median"}}, json{{"mailbox", true}}})
      CB_EXPECT_PARITY(s, rays, "kdtree", params);
  }
}

// Rays on the tree's own split planes: origins on them, lying in them (0 and -0 components),
// along their intersection lines, from outside at their crossings; and rays at the triangle
// vertices the perfect splits put planes through.
TEST(KdTreeParity, RaysOnSplitPlanes) {
  const Scene s = random_scene(57, 300);
  const PrimitiveSet prims(s);
  for (const json& params : settings()) {
    const KdTree kd(prims, Params("kdtree", kdtree_entry().params, params));
    const auto planes = split_planes(kd.tree());
    ASSERT_FALSE(planes[0].empty() && planes[1].empty() && planes[2].empty());
    auto rays = plane_rays(nonempty(planes, s.bounds()), s.bounds(), s.bounds().extent() / 16.0f, 58, 2500);
    const auto at = rays_at(vertices_on_planes(s, planes), 59);
    rays.insert(rays.end(), at.begin(), at.end());
    CB_EXPECT_PARITY(s, rays, "kdtree", params);
  }
}

// Meshes, whose vertices the perfect splits put planes through or next to: rays along the axes
// through every vertex near a plane hit the triangles meeting there at one t, and the lower id
// must win although some of them lie only on the far side of the plane.
TEST(KdTreeParity, MeshVerticesOnSplitPlanes) {
  const std::pair<const char*, double> meshes[] = {{"tetra", 4}, {"icosphere", 2}, {"cube-mesh", 4}};
  for (auto [name, size] : meshes) {
    SCOPED_TRACE(name);
    const Scene s = generate(name, {size, 75, ""});
    const PrimitiveSet prims(s);
    for (const json& params : settings()) {
      const KdTree kd(prims, Params("kdtree", kdtree_entry().params, params));
      const float tolerance = 1e-4f * max_component(s.bounds().extent());
      const auto targets = vertices_on_planes(s, split_planes(kd.tree()), 400, tolerance);
      ASSERT_GT(targets.size(), 10u);
      CB_EXPECT_PARITY(s, rays_at(targets, 76), "kdtree", params);
    }
  }
}

// Coplanar triangles (exact duplicates: equal t, the lower id must win; and overlapping ones)
// straddling the median tree's root plane x = 0, hit on that plane from both sides and by rays
// lying in it.
TEST(KdTreeParity, CoplanarTrianglesStraddlingASplit) {
  std::vector<Vec3> targets;
  const Scene s = straddling_scene(61, targets);
  const PrimitiveSet prims(s);
  const KdTree median(prims, Params("kdtree", kdtree_entry().params, {{"builder", "median"}}));
  ASSERT_FALSE(median.tree().nodes[0].is_leaf());
  ASSERT_EQ(median.tree().nodes[0].axis(), 0);
  ASSERT_EQ(median.tree().nodes[0].split, 0.0f);
  const auto rays = rays_at(targets, 62);
  expect_parity_all(s, rays);
}

// Triangles touching the plane x = 0 at a vertex or an edge from one side, triangles lying in
// it, spheres tangent to it; rays at the touching points from both sides and within the plane.
TEST(KdTreeParity, PrimitivesTouchingTheSplitPlaneOnly) {
  std::vector<Vec3> targets;
  const Scene s = touching_scene(63, targets);
  const PrimitiveSet prims(s);
  const KdTree median(prims, Params("kdtree", kdtree_entry().params, {{"builder", "median"}}));
  ASSERT_FALSE(median.tree().nodes[0].is_leaf());
  ASSERT_EQ(median.tree().nodes[0].axis(), 0);
  ASSERT_EQ(median.tree().nodes[0].split, 0.0f);
  auto rays = rays_at(targets, 64);
  const auto more = random_rays(s, 65, 1000);
  rays.insert(rays.end(), more.begin(), more.end());
  expect_parity_all(s, rays);
}

// Every primitive in one plane (z = 0.25): the padded root box is a slab a few ulps thick.
TEST(KdTreeParity, FlatScene) {
  const Scene s = flat_scene(66);
  std::vector<Ray> rays = random_rays(s, 67, 1000);
  std::mt19937 rng(68);
  std::uniform_real_distribution<float> u(-1.0f, 1.0f);
  for (int i = 0; i < 1000; ++i) {
    Ray r;
    r.org = {u(rng) * 1.5f, u(rng) * 1.5f, 0.25f};
    r.dir = {u(rng), u(rng), (i & 1) ? 0.0f : -0.0f};  // in the plane
    if (i % 4 == 2) r.org.z = 1.0f, r.dir.z = -1.0f;   // across it
    if (r.dir == Vec3(0.0f)) r.dir = Vec3(1, 0, 0);
    rays.push_back(r);
  }
  expect_parity_all(s, rays);
}

TEST(KdTreeParity, PrimitivesSpanningManyLeavesAndGrazingRays) {
  const Scene s = spanning_scene(69);
  auto rays = grazing_rays(70, 1500);
  const auto more = random_rays(s, 71, 1500);
  rays.insert(rays.end(), more.begin(), more.end());
  expect_parity_all(s, rays);
  const Scene e = early_hit_scene();
  auto early = random_rays(e, 72, 500);
  early.push_back(early_hit_ray());
  expect_parity_all(e, early);
}

// Primitives one ulp beyond the median tree's root plane (see spatial_cases.hpp), placed off
// x = 0 so that the rounding of the plane's t is that of a typical plane.
TEST(KdTreeParity, PrimitivesJustBeyondASplitPlane) {
  Scene s = pinned_scene(73, 40, -3.0f, 4.5f);
  const PrimitiveSet before(s);
  const json median = {{"builder", "median"}};
  const KdTree kd(before, Params("kdtree", kdtree_entry().params, median));
  ASSERT_FALSE(kd.tree().nodes[0].is_leaf());
  ASSERT_EQ(kd.tree().nodes[0].axis(), 0);
  const float plane = kd.tree().nodes[0].split;  // the midpoint: it stays as triangles are added
  const Box3 box = before.scene_bounds();
  const std::size_t first = s.triangles.size();
  add_near_plane_pairs(s, plane, Box3{{plane - 1.0f, -0.8f, -0.8f}, {plane + 1.0f, 0.8f, 0.8f}},
                       48);
  ASSERT_EQ(s.bounds().lo, box.lo);
  ASSERT_EQ(s.bounds().hi, box.hi);
  expect_parity_all(s, near_plane_rays(s, first, 48, 74, 6000));
}

TEST(KdTreeParity, SpdScenes) {
  CB_REQUIRE_SPD(spd);
  expect_spd_parity(spd, "kdtree",
                    {json::object(), {{"builder", "median"}}, {{"mailbox", true}}}, false);
}

TEST(KdTreeParity, SpdScenesAtStandardSize) {
  CB_REQUIRE_SPD(spd);
  expect_spd_parity(spd, "kdtree", {json::object()}, true);
}

}  // namespace
}  // namespace cb::test
