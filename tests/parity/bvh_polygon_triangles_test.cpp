// Parity with brute force of the BVH and the kd-tree with polygons split into triangles
// (polygons=triangles / large): the hit must be brute force's (polygon id, triangle index, t,
// u, v bit for bit, which check_parity compares), also on rays through the edges and vertices
// that a polygon's triangles share, where exact ties between triangles of one polygon and
// between coincident polygons have to resolve as brute force resolves them.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include "parity.hpp"
#include "accel/registry.hpp"
#include "scene/primitive_set.hpp"
#include "spd_parity.hpp"
#include "test_support.hpp"

namespace cb::test {
namespace {

std::vector<nlohmann::json> split_settings() {
  std::vector<nlohmann::json> out;
  for (int width : {2, 4, 8})
    for (int leaf : {1, 4})
      out.push_back({{"width", width}, {"leaf_size", leaf}, {"polygons", "triangles"}});
  out.push_back({{"width", 8}, {"polygons", "large"}});
  out.push_back({{"width", 8}, {"polygons", "triangles"}, {"leaf_triangles", "inline"}});
  out.push_back({{"width", 8}, {"polygons", "triangles"}, {"leaf_triangles", "simd"}});
  return out;
}

// The kd-tree's: its leaves refer to a polygon's triangles, the tree is built on whole polygons.
std::vector<nlohmann::json> kd_split_settings() {
  return {{{"polygons", "triangles"}},
          {{"polygons", "large"}, {"mailbox", true}},
          {{"polygons", "triangles"}, {"builder", {{"name", "median"}, {"leaf_size", 1}}}}};
}

// A concave comb with integer vertices in z = 0 (20 vertices, 18 triangles: above the size at
// which PrimitiveSet walks a polygon's own BVH), `copies` times at the same place.
Scene comb_scene(int copies) {
  std::vector<Vec3> v;
  for (int i = 0; i < 9; ++i) {
    v.push_back(Vec3(float(2 * i), 0.0f, 0.0f));
    v.push_back(Vec3(float(2 * i + 1), float(4 + i % 3), 0.0f));
  }
  v.push_back(Vec3(18.0f, 0.0f, 0.0f));
  v.push_back(Vec3(18.0f, -6.0f, 0.0f));
  std::reverse(v.begin(), v.end());
  Scene s;
  s.add_material(Material{});
  for (int i = 0; i < copies; ++i) s.add_polygon(v.data(), uint32_t(v.size()), 0, Side::both);
  return s;
}

// Rays at every vertex and edge midpoint of polygon 0's triangulation (exact in float for
// the comb: its vertices are small integers), straight down and obliquely, from both sides.
std::vector<Ray> vertex_and_midpoint_rays(const PrimitiveSet& prims) {
  std::vector<Vec3> targets;
  for (const auto& t : prims.polygon_triangles(0)) {
    const Vec3 p[3] = {t.v0, t.v1, t.v2};
    for (int k = 0; k < 3; ++k) {
      targets.push_back(p[k]);
      targets.push_back((p[k] + p[(k + 1) % 3]) * 0.5f);
    }
  }
  std::vector<Ray> rays;
  for (const Vec3& target : targets)
    for (const Vec3 d : {Vec3(0, 0, -1), Vec3(0.25f, -0.5f, -1), Vec3(-1, 0.125f, -0.5f)}) {
      Ray r;
      r.org = target - 8.0f * d;
      r.dir = d;
      rays.push_back(r);
      r.org = target + 8.0f * d;  // from below
      r.dir = -d;
      rays.push_back(r);
    }
  return rays;
}

// Random rays at points along every edge two triangles of a polygon share (the diagonal of a
// quad, the fan of a star), from random origins far off: the rounded entry distance of one
// triangle's box then often exceeds the other's equal t.
std::vector<Ray> shared_edge_rays(const PrimitiveSet& prims, uint32_t seed, int per_edge) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> along(0.0f, 1.0f), dir(-1.0f, 1.0f);
  std::vector<Ray> rays;
  for (uint32_t id = 0; id < prims.size(); ++id) {
    if (prims.type(id) != PrimType::polygon) continue;
    const auto tris = prims.polygon_triangles(id);
    for (std::size_t i = 0; i < tris.size(); ++i)
      for (std::size_t j = i + 1; j < tris.size(); ++j) {
        const Vec3 a[3] = {tris[i].v0, tris[i].v1, tris[i].v2};
        const Vec3 b[3] = {tris[j].v0, tris[j].v1, tris[j].v2};
        for (int k = 0; k < 3; ++k)
          for (int l = 0; l < 3; ++l) {
            const Vec3 p = a[k], q = a[(k + 1) % 3];
            const bool shared = (p == b[l] && q == b[(l + 1) % 3]) || (q == b[l] && p == b[(l + 1) % 3]);
            if (!shared) continue;
            for (int n = 0; n < per_edge; ++n) {
              const Vec3 target = p + along(rng) * (q - p);
              const Vec3 d = glm::normalize(Vec3(dir(rng), dir(rng), dir(rng)) + Vec3(1e-3f));
              Ray r;
              r.org = target - 30.0f * d;
              r.dir = d;
              rays.push_back(r);
            }
          }
      }
  }
  return rays;
}

// Large quads and a 24-point star in random planes (two-sided), each other one overlapping.
Scene quads_scene(uint32_t seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> u(-1.0f, 1.0f);
  Scene s;
  s.add_material(Material{});
  for (int i = 0; i < 12; ++i) {
    const Vec3 c(4 * u(rng), 4 * u(rng), 4 * u(rng));
    const Vec3 a = glm::normalize(Vec3(u(rng), u(rng), u(rng)) + Vec3(1e-3f));
    const Vec3 b = glm::normalize(glm::cross(a, glm::normalize(Vec3(u(rng), u(rng), u(rng) + 2))));
    const float size = 3.0f + 3.0f * u(rng);
    std::vector<Vec3> q;
    if (i % 4 == 3) {
      for (int k = 0; k < 48; ++k) {
        const float ang = kPi * float(k) / 24.0f, r = (k % 2) ? size : size * 0.4f;
        q.push_back(c + r * std::cos(ang) * a + r * std::sin(ang) * b);
      }
    } else {
      q = {c - a * size - b * size, c + a * size - b * size, c + a * size + b * size,
           c - a * size + b * size};
    }
    s.add_polygon(q.data(), uint32_t(q.size()), 0, Side::both);
  }
  return s;
}

TEST(BvhPolygonTriangles, RaysThroughSharedEdgesAndVertices) {
  const Scene scene = comb_scene(1);
  const PrimitiveSet prims(scene);
  ASSERT_GT(prims.polygon_triangles(0).size(), kPolygonBvhMinTriangles);
  std::vector<Ray> rays = vertex_and_midpoint_rays(prims);
  const auto more = shared_edge_rays(prims, 5, 20);
  rays.insert(rays.end(), more.begin(), more.end());
  // The case is only a test of tie-breaking if some rays hit two triangles of the polygon at
  // exactly the same t; and the watertight kernel must leave no ray through the interior
  // edges unhit, so brute force hits every one.
  int ties = 0, hits = 0;
  for (const Ray& ray : rays) {
    const PreparedRay r(ray);
    std::vector<float> ts;
    for (const auto& t : prims.polygon_triangles(0)) {
      TriangleHit th;
      if (intersect_triangle(t.v0, t.v1, t.v2, t.side, r, r.tmin, r.tmax, th)) ts.push_back(th.t);
    }
    hits += !ts.empty();
    std::sort(ts.begin(), ts.end());
    ties += ts.size() >= 2 && ts[0] == ts[1];
  }
  EXPECT_EQ(hits, int(rays.size()));
  EXPECT_GT(ties, 10);
  for (const auto& params : split_settings()) CB_EXPECT_PARITY(scene, rays, "bvh", params);
  for (const auto& params : kd_split_settings()) CB_EXPECT_PARITY(scene, rays, "kdtree", params);
  for (const char* polygons : {"triangles", "large"})
    CB_EXPECT_PARITY(scene, rays, "bvh-sphere", (nlohmann::json{{"polygons", polygons}}));
}

// Two coincident combs: equal-t hits of polygons 0 and 1 must go to 0. With polygons split, a
// triangle's box is small and flat, and before the slab test's near side was made conservative
// against best.t (src/core/ray_box.hpp) its entry distance rounded above the equal t, so
// polygon 0's triangle was culled after polygon 1's was hit (about 1 ray in 60 here).
TEST(BvhPolygonTriangles, CoincidentPolygonsTieToTheLowerId) {
  const Scene scene = comb_scene(2);
  const PrimitiveSet prims(scene);
  const std::vector<Ray> rays = shared_edge_rays(prims, 5, 20);
  for (const auto& params : split_settings()) CB_EXPECT_PARITY(scene, rays, "bvh", params);
  for (const auto& params : kd_split_settings()) CB_EXPECT_PARITY(scene, rays, "kdtree", params);
}

TEST(BvhPolygonTriangles, RandomRaysThroughSharedEdges) {
  for (uint32_t seed : {1u, 2u, 3u}) {
    const Scene scene = quads_scene(seed);
    const PrimitiveSet prims(scene);
    const std::vector<Ray> rays = shared_edge_rays(prims, seed, 40);
    for (const auto& params : split_settings()) CB_EXPECT_PARITY(scene, rays, "bvh", params);
    for (const auto& params : kd_split_settings()) CB_EXPECT_PARITY(scene, rays, "kdtree", params);
  for (const auto& params : kd_split_settings()) CB_EXPECT_PARITY(scene, rays, "kdtree", params);
    CB_EXPECT_PARITY(scene, rays, "bvh-sphere", (nlohmann::json{{"polygons", "triangles"}}));
  }
}

// Random scenes with many-vertex polygons: convex quads, concave stars of 10 and 48 vertices
// (random_scene), and random rays and eye rays.
TEST(BvhPolygonTriangles, RandomScenes) {
  for (uint32_t seed : {21u, 22u}) {
    const Scene s = random_scene(seed, 400);
    const auto rays = random_rays(s, seed, 1500);
    const auto eye = camera_rays(s, 24, 24);
    for (const auto& params : split_settings()) {
      CB_EXPECT_PARITY(s, rays, "bvh", params);
      CB_EXPECT_PARITY(s, eye, "bvh", params);
    }
    for (const auto& params : kd_split_settings()) {
      CB_EXPECT_PARITY(s, rays, "kdtree", params);
      CB_EXPECT_PARITY(s, eye, "kdtree", params);
    }
  }
}

// Found by the sweep's first_mismatch (bvh-sphere, polygons=large, gears-s1 diffuse rays): a
// ray leaving a gear's top face (z = 1) upwards "hit" that face again at t = +9.2e-7 on one of
// its ear-clipped slivers, where the plane is at t = -1e-6. Brute force's polygon test culled
// the sliver's flat box, the split polygon's bounding sphere did not: a false hit of the
// triangle kernel, not of the hierarchy (scene/ray_triangle.hpp now recomputes such a t).
TEST(BvhPolygonTriangles, ARayLeavingAGearFaceDoesNotHitItAgain) {
  CB_REQUIRE_SPD(spd);
  const Scene scene = load_scene(spd / "gears-s1.nff");
  Ray r;
  r.org = Vec3(0.3853284418582916f, 0.39529794454574585f, 1.0000005960464478f);
  r.dir = Vec3(0.3869597613811493f, 0.7234760522842407f, 0.5717031955718994f);
  const PrimitiveSet prims(scene);
  Hit h;
  if (make_strategy("bvh-sphere", {{"polygons", "large"}}, prims)->intersect(r, h)) {
    EXPECT_GT(h.t, 1e-3f) << "primitive " << h.prim;
  }
  CB_EXPECT_PARITY(scene, std::vector<Ray>{r}, "bvh-sphere", (nlohmann::json{{"polygons", "large"}}));
  CB_EXPECT_PARITY(scene, std::vector<Ray>{r}, "bvh", (nlohmann::json{{"builder", "median"}}));
  for (const auto& params : kd_split_settings())
    CB_EXPECT_PARITY(scene, std::vector<Ray>{r}, "kdtree", params);
}

TEST(BvhPolygonTriangles, SpdScenes) {
  CB_REQUIRE_SPD(spd);
  expect_spd_parity(spd, "bvh", split_settings(), false);
  expect_spd_parity(spd, "bvh-sphere", {{{"polygons", "triangles"}}}, false);
  expect_spd_parity(spd, "kdtree", kd_split_settings(), false);
}

TEST(BvhPolygonTriangles, SpdScenesAtStandardSize) {
  CB_REQUIRE_SPD(spd);
  expect_spd_parity(spd, "bvh", {{{"width", 8}, {"polygons", "triangles"}},
                                 {{"width", 2}, {"polygons", "triangles"}}}, true);
  expect_spd_parity(spd, "kdtree", {{{"polygons", "triangles"}}}, true);
}

}  // namespace
}  // namespace cb::test
