// The pathological scene of issue 9: 10^6 unit spheres overlapping in one spot (centres within
// 0.01 of the origin). Built once per test executable, shared by the grid, octree, hybrid and
// BVH cap tests.
#pragma once

#include <memory>
#include <random>

#include "scene/primitive_set.hpp"
#include "scene/scene.hpp"

namespace cb::test {

inline const PrimitiveSet& one_spot_spheres() {
  static const auto prims = [] {
    Scene scene;
    scene.add_material({});
    std::mt19937 rng(9);
    std::uniform_real_distribution<float> u(-0.01f, 0.01f);
    for (int i = 0; i < 1'000'000; ++i) {
      Sphere s;
      s.center = Vec3(u(rng), u(rng), u(rng));
      scene.add(s);
    }
    return std::make_unique<PrimitiveSet>(scene);
  }();
  return *prims;
}

}  // namespace cb::test
