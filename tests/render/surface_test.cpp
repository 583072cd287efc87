// Tests of the surface at a hit: the point lies within its error bound of the exact surface
// (triangles, polygons, spheres, cones, far from the origin), and the normal conventions
// (orientation, facing the ray, smooth-normal flips).
#include "render/surface.hpp"

#include <gtest/gtest.h>

#include <random>

#include "core/error.hpp"

#include "test_scenes.hpp"

namespace cb {
namespace {

constexpr float kFar = 1e5f;

bool within(const DVec3& exact, const SurfacePoint& s) {
  const DVec3 d = glm::abs(exact - DVec3(s.p));
  return d.x <= double(s.err.x) && d.y <= double(s.err.y) && d.z <= double(s.err.z);
}

// Hits on a one-primitive scene from random directions around it.
template <class Check>
void for_hits(const Scene& scene, Vec3 center, float spread, int n, Check check) {
  test::Brute b(scene);
  const SurfaceGeometry geo(scene);
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> u(-1.0f, 1.0f);
  int hits = 0;
  for (int i = 0; i < n; ++i) {
    Ray r;
    r.org = center + Vec3(u(rng), u(rng), u(rng)) * spread * 4.0f + Vec3(0, 0, 5.0f * spread);
    const Vec3 target = center + Vec3(u(rng), u(rng), u(rng)) * spread * 0.7f;
    r.dir = glm::normalize(target - r.org);
    Hit h;
    if (!b.strategy->intersect(r, h)) continue;
    ++hits;
    check(r, h, geo.at(r, h));
  }
  EXPECT_GT(hits, n / 4);
}

TEST(Surface, TrianglePointWithinBoundFarFromOrigin) {
  Scene s;
  Triangle t;
  t.v[0] = Vec3(kFar) + Vec3(-1, -1, 0.3f);
  t.v[1] = Vec3(kFar) + Vec3(1.2f, -0.8f, -0.2f);
  t.v[2] = Vec3(kFar) + Vec3(0.1f, 1.1f, 0.1f);
  t.side = Side::both;
  s.add(t);
  s.add_material(Material{});
  for_hits(s, Vec3(kFar), 1.0f, 400, [&](const Ray&, const Hit& h, const SurfacePoint& sp) {
    const double b1 = h.u, b2 = h.v, b0 = 1.0 - b1 - b2;
    const DVec3 exact = b0 * DVec3(t.v[0]) + b1 * DVec3(t.v[1]) + b2 * DVec3(t.v[2]);
    EXPECT_TRUE(within(exact, sp));
    const Vec3 ng = glm::normalize(glm::cross(t.v[1] - t.v[0], t.v[2] - t.v[0]));
    EXPECT_NEAR(glm::dot(sp.ng, ng), 1.0f, 1e-5f);  // the winding's front, whatever the ray
  });
}

TEST(Surface, SpherePointReprojectedWithinBound) {
  for (const float offset : {0.0f, kFar}) {
    Scene s;
    const Vec3 c = Vec3(offset) + Vec3(0.3f, -0.2f, 0.1f);
    const float radius = 1.5f;
    test::add_sphere(s, c, radius, 0);
    s.add_material(Material{});
    for_hits(s, c, radius, 400, [&](const Ray& r, const Hit&, const SurfacePoint& sp) {
      const DVec3 q = DVec3(sp.p) - DVec3(c);
      const DVec3 exact = DVec3(c) + double(radius) * q / glm::length(q);
      EXPECT_TRUE(within(exact, sp)) << offset;
      EXPECT_LT(glm::dot(sp.ng, r.dir), 0.0f);  // front-only sphere: hit from outside
      EXPECT_EQ(sp.nf, sp.ng);
      EXPECT_EQ(sp.ns, sp.nf);
    });
  }
}

TEST(Surface, ConePointWithinBound) {
  Scene s;
  s.add_material(Material{});
  Cone cone;
  cone.base = Vec3(kFar) + Vec3(0, -1, 0);
  cone.apex = Vec3(kFar) + Vec3(0.2f, 1, 0.1f);
  cone.base_radius = 1.0f;
  cone.apex_radius = 0.4f;
  s.add(cone);
  const ConeFrame f = make_cone_frame(cone);
  for_hits(s, Vec3(kFar), 1.0f, 400, [&](const Ray& r, const Hit&, const SurfacePoint& sp) {
    // The nearest exact cone point at the same height.
    const DVec3 w(f.axis), q = DVec3(sp.p) - DVec3(f.base);
    const double z = glm::dot(q, w);
    const DVec3 perp = q - z * w;
    const DVec3 exact = DVec3(f.base) + z * w +
                        perp * ((double(f.base_radius) + double(f.slope) * z) / glm::length(perp));
    EXPECT_TRUE(within(exact, sp));
    EXPECT_LT(glm::dot(sp.ng, r.dir), 0.0f);  // outward, seen from outside
  });
}

TEST(Surface, SphereNormalsBySideAndRay) {
  Scene s;
  s.add_material(Material{});
  test::add_sphere(s, {0, 0, 0}, 1.0f, 0, Side::back);   // inside visible
  test::add_sphere(s, {5, 0, 0}, 1.0f, 0, Side::both);
  const SurfaceGeometry geo(s);
  Ray r;
  r.dir = {0, 0, 1};
  Hit h;
  h.prim = 0;
  h.t = 1.0f;  // from the centre to (0, 0, 1)
  SurfacePoint sp = geo.at(r, h);
  EXPECT_EQ(sp.ng, Vec3(0, 0, -1));  // inward for Side::back
  EXPECT_EQ(sp.nf, Vec3(0, 0, -1));
  // Side::both, hit from inside: outward geometric normal, facing normal inward.
  r.org = {5, 0, 0};
  h.prim = 1;
  sp = geo.at(r, h);
  EXPECT_EQ(sp.ng, Vec3(0, 0, 1));
  EXPECT_EQ(sp.nf, Vec3(0, 0, -1));
  EXPECT_EQ(sp.ns, sp.nf);
}

TEST(Surface, SmoothTriangleNormalTurnedToTheViewer) {
  Scene s;
  s.add_material(Material{});
  Triangle t;
  t.v[0] = {0, 0, 0};
  t.v[1] = {1, 0, 0};
  t.v[2] = {0, 1, 0};  // front: +z
  // Vertex normals on the far side (-z), as at SPD teapot singularities.
  t.n[0] = t.n[1] = t.n[2] = glm::normalize(Vec3(0.2f, 0.0f, -1.0f));
  t.has_normals = true;
  t.side = Side::both;
  s.add(t);
  const SurfaceGeometry geo(s);
  Ray r;
  r.org = {0.25f, 0.25f, 1.0f};
  r.dir = {0, 0, -1};
  Hit h;
  h.prim = 0;
  h.t = 1.0f;
  h.u = h.v = 0.25f;
  SurfacePoint sp = geo.at(r, h);
  EXPECT_EQ(sp.ng, Vec3(0, 0, 1));
  EXPECT_GT(sp.ns.z, 0.0f);  // back on the viewer's side
  EXPECT_NEAR(glm::length(sp.ns), 1.0f, 1e-6f);
  EXPECT_NEAR(sp.ns.x, -0.2f / std::sqrt(1.04f), 1e-6f);
  // From below the same normals already face the viewer: kept as interpolated.
  r.org = {0.25f, 0.25f, -1.0f};
  r.dir = {0, 0, 1};
  sp = geo.at(r, h);
  EXPECT_EQ(sp.nf, Vec3(0, 0, -1));
  EXPECT_NEAR(sp.ns.x, 0.2f / std::sqrt(1.04f), 1e-6f);
  EXPECT_LT(sp.ns.z, 0.0f);
}

TEST(Surface, ConcavePolygonUsesTheHitTriangle) {
  Scene s;
  s.add_material(Material{});
  // An L-shaped (concave) hexagon in the plane z = 2, front +z.
  const Vec3 v[6] = {{0, 0, 2}, {2, 0, 2}, {2, 1, 2}, {1, 1, 2}, {1, 2, 2}, {0, 2, 2}};
  s.add_polygon(v, 6, 0, Side::front);
  test::Brute b(s);
  const SurfaceGeometry geo(s);
  int subs_seen = 0;
  uint32_t last_sub = 999;
  for (float x = 0.05f; x < 2.0f; x += 0.1f)
    for (float y = 0.05f; y < 2.0f; y += 0.1f) {
      Ray r;
      r.org = {x, y, 5.0f};
      r.dir = {0, 0, -1};
      Hit h;
      if (!b.strategy->intersect(r, h)) continue;
      const SurfacePoint sp = geo.at(r, h);
      EXPECT_NEAR(sp.p.x, x, 1e-5f);
      EXPECT_NEAR(sp.p.y, y, 1e-5f);
      EXPECT_LE(std::fabs(sp.p.z - 2.0f), sp.err.z);  // exactly in the plane, within the bound
      EXPECT_EQ(sp.ng, Vec3(0, 0, 1));
      if (h.sub != last_sub) ++subs_seen, last_sub = h.sub;
    }
  EXPECT_GT(subs_seen, 1);
}

TEST(Surface, MissingMaterialIsAnInputError) {
  Scene s;
  test::add_sphere(s, {0, 0, 0}, 1.0f, 0);  // material 0, but the scene has none
  EXPECT_THROW(SurfaceGeometry{s}, InputError);
  s.add_material(Material{});
  EXPECT_NO_THROW(SurfaceGeometry{s});
}

}  // namespace
}  // namespace cb
