// Every primitive kernel must report a hit it finds on [tmin, inf] also when tmax is exactly that
// hit's t. Strategies shrink tmax to the closest hit so far; a kernel that loses a hit at
// t == tmax lets the test order decide an exact tie between two primitives, and the lower id no
// longer always wins (found as bvh vs grid disagreements on two SPD rings eye rays: a cylinder
// whose double root rounded down to the other primitive's float t).
#include <gtest/gtest.h>

#include "core/rng.hpp"
#include "scene/ray_cone.hpp"
#include "scene/ray_sphere.hpp"
#include "scene/ray_triangle.hpp"

namespace cb {
namespace {

Vec3 random_point(Rng& rng, float scale) {
  return {scale * (2 * rng.uniform() - 1), scale * (2 * rng.uniform() - 1), scale * (2 * rng.uniform() - 1)};
}

// Rays from a shell around the origin aimed at points near it, so most of them hit.
PreparedRay random_ray(Rng& rng) {
  const Vec3 org = random_point(rng, 20.0f);
  const Vec3 target = random_point(rng, 1.0f);
  return PreparedRay(Ray{org, 0.0f, target - org, kInf});
}

// Runs `hit(ray, tmax, t)` on many random rays; every hit at t must be found again with tmax = t.
template <class Kernel>
void expect_hits_survive_tmax_equal_to_t(uint32_t purpose, Kernel hit) {
  Rng rng({0, 0, 0, purpose});
  int hits = 0, lost = 0;
  for (int i = 0; i < 20000; ++i) {
    const PreparedRay r = random_ray(rng);
    float t = 0;
    if (!hit(rng, r, kInf, t)) continue;
    ++hits;
    float again = 0;
    if (!hit(rng, r, t, again) || again != t) ++lost;
  }
  ASSERT_GT(hits, 1000) << "the rays should mostly hit";
  EXPECT_EQ(lost, 0) << "of " << hits << " hits";
}

TEST(KernelTie, ConeKeepsAHitAtTmaxEqualToT) {
  const ConeFrame cylinder = make_cone_frame(Cone{{0.1f, -0.3f, -1}, 0.7f, {-0.2f, 0.4f, 1.3f}, 0.7f, 0, Side::both});
  const ConeFrame cone = make_cone_frame(Cone{{0.3f, 0.1f, -0.9f}, 0.9f, {-0.1f, -0.2f, 1.1f}, 0.05f, 0, Side::both});
  expect_hits_survive_tmax_equal_to_t(1, [&](Rng&, const PreparedRay& r, float tmax, float& t) {
    return intersect_cone(cylinder, r, 0.0f, tmax, t);
  });
  expect_hits_survive_tmax_equal_to_t(2, [&](Rng&, const PreparedRay& r, float tmax, float& t) {
    return intersect_cone(cone, r, 0.0f, tmax, t);
  });
}

TEST(KernelTie, SphereKeepsAHitAtTmaxEqualToT) {
  expect_hits_survive_tmax_equal_to_t(3, [](Rng&, const PreparedRay& r, float tmax, float& t) {
    return intersect_sphere({0.1f, 0.2f, -0.3f}, 0.9f, Side::both, r, 0.0f, tmax, t);
  });
}

TEST(KernelTie, TriangleKeepsAHitAtTmaxEqualToT) {
  expect_hits_survive_tmax_equal_to_t(4, [](Rng&, const PreparedRay& r, float tmax, float& t) {
    TriangleHit h;
    if (!intersect_triangle({-1, -1, 0.2f}, {1.2f, -0.9f, -0.1f}, {0.1f, 1.1f, 0.3f}, Side::both, r, 0.0f, tmax, h))
      return false;
    t = h.t;
    return true;
  });
}

}  // namespace
}  // namespace cb
