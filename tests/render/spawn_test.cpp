// Tests of secondary-ray spawning: the offset origin lies strictly on the side the ray leaves
// to, and rays leaving a surface 1e5 from the origin never hit it again — while the same rays
// from the unoffset hit point do (the test can fail).
#include "render/spawn.hpp"

#include <gtest/gtest.h>

#include <random>

#include "test_scenes.hpp"

namespace cb {
namespace {

constexpr float kFar = 1e5f;

struct SelfHits {
  int rays = 0, offset_hits = 0, naive_hits = 0;
};

// Shoots at a one-primitive, two-sided scene, then leaves each hit point in random directions
// on both sides; the only thing such a ray could hit is its own surface.
SelfHits self_hits(const Scene& scene, Vec3 center, float size, Vec3 above = Vec3(0, 0, 1)) {
  test::Brute b(scene);
  const SurfaceGeometry geo(scene);
  std::mt19937 rng(11);
  std::uniform_real_distribution<float> u(-1.0f, 1.0f);
  SelfHits out;
  for (int i = 0; i < 600; ++i) {
    Ray r;
    r.org = center + Vec3(u(rng), u(rng), u(rng)) * size * 0.5f + 4.0f * size * above;
    const Vec3 spread = Vec3(u(rng), u(rng), u(rng)) * (Vec3(1.0f) - glm::abs(above));
    r.dir = glm::normalize(center + spread * size * 0.6f - r.org);
    Hit h;
    if (!b.strategy->intersect(r, h)) continue;
    const SurfacePoint s = geo.at(r, h);
    // For a convex surface seen from outside, rays leaving into the outer half-space and
    // (sphere: grazing-free) tangent directions must not come back.
    Vec3 w(u(rng), u(rng), u(rng));
    if (glm::dot(w, s.nf) < 0.0f) w = -w;
    w = glm::normalize(w + 0.05f * s.nf);
    ++out.rays;
    if (b.strategy->occluded(spawn_ray(s, w))) ++out.offset_hits;
    Ray naive;
    naive.org = s.p;
    naive.dir = w;
    naive.tmin = 0.0f;
    if (b.strategy->occluded(naive)) ++out.naive_hits;
  }
  return out;
}

TEST(Spawn, NoSelfHitsOnASphereFarFromOrigin) {
  Scene s;
  s.add_material(Material{});
  test::add_sphere(s, Vec3(kFar, kFar, -kFar), 1.0f, 0, Side::both);
  const SelfHits h = self_hits(s, Vec3(kFar, kFar, -kFar), 1.0f);
  EXPECT_GT(h.rays, 200);
  EXPECT_EQ(h.offset_hits, 0);
  EXPECT_GT(h.naive_hits, h.rays / 10);  // without the offset the test would fail
}

TEST(Spawn, NoSelfHitsOnATriangleFarFromOrigin) {
  Scene s;
  s.add_material(Material{});
  Triangle t;
  t.v[0] = Vec3(kFar) + Vec3(-3, -2, 0.5f);
  t.v[1] = Vec3(kFar) + Vec3(3, -2.5f, -0.5f);
  t.v[2] = Vec3(kFar) + Vec3(0, 3, 0.2f);
  t.side = Side::both;
  s.add(t);
  const SelfHits h = self_hits(s, Vec3(kFar), 2.0f);
  EXPECT_GT(h.rays, 200);
  EXPECT_EQ(h.offset_hits, 0);
  EXPECT_GT(h.naive_hits, h.rays / 10);
}

// A floor in a coordinate plane: the hit point is exact in that coordinate, so a per-axis bound
// is zero there, yet the triangle kernel's rounding of t for rays leaving along the floor can
// still report the floor itself (the bound must cover the in-plane coordinate scale, too).
TEST(Spawn, NoSelfHitsOnAxisAlignedFloors) {
  for (const float height : {0.0f, 0.5f}) {
    Scene floor;
    floor.add_material(Material{});
    const Vec3 v[4] = {{-10, height, 10}, {10, height, 10}, {10, height, -10}, {-10, height, -10}};
    floor.add_polygon(v, 4, 0, Side::both);
    const SelfHits f = self_hits(floor, Vec3(0, height, 0), 8.0f, Vec3(0, 1, 0));
    EXPECT_GT(f.rays, 200);
    EXPECT_EQ(f.offset_hits, 0) << height;

    Scene wall;
    wall.add_material(Material{});
    Triangle t;
    t.v[0] = {-10, -10, height};
    t.v[1] = {10, -10, height};
    t.v[2] = {0, 10, height};  // in the plane z = height
    t.side = Side::both;
    wall.add(t);
    const SelfHits w = self_hits(wall, Vec3(0, 0, height), 8.0f);
    EXPECT_GT(w.rays, 200);
    EXPECT_EQ(w.offset_hits, 0) << height;
  }
}

TEST(Spawn, OffsetOriginIsStrictlyOnTheLeavingSide) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<float> u(-1.0f, 1.0f);
  const Vec3 v0 = Vec3(kFar) + Vec3(-1, -1, 0.3f), v1 = Vec3(kFar) + Vec3(1, -0.7f, -0.4f),
             v2 = Vec3(kFar) + Vec3(0.2f, 1, 0.1f);
  const DVec3 n = glm::normalize(glm::cross(DVec3(v1) - DVec3(v0), DVec3(v2) - DVec3(v0)));
  for (int i = 0; i < 2000; ++i) {
    float b1 = 0.5f * (u(rng) + 1.0f), b2 = 0.5f * (u(rng) + 1.0f);
    if (b1 + b2 > 1.0f) b1 = 1.0f - b1, b2 = 1.0f - b2;
    const float b0 = 1.0f - b1 - b2;
    SurfacePoint s;
    s.p = b0 * v0 + b1 * v1 + b2 * v2;
    s.err = gamma_bound(7) * (glm::abs(b0 * v0) + glm::abs(b1 * v1) + glm::abs(b2 * v2));
    s.ng = Vec3(n);
    for (const float side : {1.0f, -1.0f}) {
      const Vec3 o = offset_ray_origin(s.p, s.err, s.ng, side * s.ng);
      const double dist = glm::dot(DVec3(o) - DVec3(v0), n);  // exact plane distance
      EXPECT_GT(side * dist, 0.0) << i;
    }
  }
}

TEST(Spawn, RayToTargetEndsThere) {
  SurfacePoint s;
  s.p = {1, 2, 3};
  s.err = Vec3(1e-6f);
  s.ng = s.nf = {0, 1, 0};
  const Ray r = spawn_ray_to(s, {1, 7, 3});
  EXPECT_EQ(r.tmin, 0.0f);
  EXPECT_GT(r.org.y, 2.0f);  // moved off the surface toward the target
  EXPECT_NEAR(glm::length(r.dir), 1.0f, 1e-6f);
  EXPECT_NEAR(r.tmax, 5.0f, 1e-5f);
  EXPECT_LT(r.tmax, 5.0f);
}

}  // namespace
}  // namespace cb
