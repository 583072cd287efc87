// Scene::bounds_of must contain the real primitive, not only its float-rounded corners: the
// box tests of every strategy cull by it.
#include <gtest/gtest.h>

#include <random>

#include "scene/scene.hpp"

namespace cb {
namespace {

TEST(SceneBounds, SphereBoxesContainTheRealSphereWhereverRoundingGoes) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<float> pos(-4e7f, 4e7f), rad(0.01f, 5.0f);
  Scene s;
  s.add_material(Material{});
  for (int i = 0; i < 2000; ++i) s.add(Sphere{Vec3(pos(rng), pos(rng) * 1e-3f, pos(rng) * 1e-6f), rad(rng), 0, Side::front});
  int strictly_wider = 0;
  for (uint32_t id = 0; id < s.prims.size(); ++id) {
    const Sphere& sp = s.spheres[id];
    const Box3 b = s.bounds_of(id);
    for (int a = 0; a < 3; ++a) {
      ASSERT_LE(double(b.lo[a]), double(sp.center[a]) - double(sp.radius)) << id << " axis " << a;
      ASSERT_GE(double(b.hi[a]), double(sp.center[a]) + double(sp.radius)) << id << " axis " << a;
      strictly_wider += b.lo[a] < sp.center[a] - sp.radius;  // beyond the nearest-rounded box
    }
  }
  EXPECT_GT(strictly_wider, 0) << "rounding to nearest would have been too tight somewhere";
}

TEST(SceneBounds, ConeBoxesContainBothEndDiscs) {
  std::mt19937 rng(4);
  std::uniform_real_distribution<float> u(-1, 1);
  Scene s;
  s.add_material(Material{});
  for (int i = 0; i < 500; ++i) {
    Cone c;
    c.base = Vec3(3.3e7f + 8 * u(rng), u(rng), u(rng));
    c.apex = c.base + Vec3(u(rng), u(rng), 1 + u(rng));
    c.base_radius = 0.5f + 0.4f * u(rng), c.apex_radius = 0.2f + 0.1f * u(rng);
    s.add(c);
  }
  for (uint32_t id = 0; id < s.prims.size(); ++id) {
    const Cone& c = s.cones[id];
    const Box3 b = s.bounds_of(id);
    // Points on both rims, in double: each must lie in the box.
    const DVec3 w = glm::normalize(DVec3(c.apex) - DVec3(c.base));
    const DVec3 p = glm::normalize(glm::cross(w, std::fabs(w.x) < 0.9 ? DVec3(1, 0, 0) : DVec3(0, 1, 0)));
    const DVec3 q = glm::cross(w, p);
    for (int k = 0; k < 64; ++k) {
      const double phi = k * (6.283185307179586 / 64);
      for (const auto& [end, r] : {std::pair{c.base, c.base_radius}, std::pair{c.apex, c.apex_radius}}) {
        const DVec3 x = DVec3(end) + double(r) * (std::cos(phi) * p + std::sin(phi) * q);
        for (int a = 0; a < 3; ++a) {
          ASSERT_LE(double(b.lo[a]), x[a]) << id;
          ASSERT_GE(double(b.hi[a]), x[a]) << id;
        }
      }
    }
  }
}

}  // namespace
}  // namespace cb
