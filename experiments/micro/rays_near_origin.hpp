// The kernel benchmarks' fixed rays: from a sphere of radius 4 around the origin toward points in
// [-1.5, 1.5]^3, so that about half of them meet a unit-sized primitive at the origin. The same
// rays for a seed on every machine (SplitMix64).
#pragma once

#include <cstdint>
#include <vector>

#include "core/prepared_ray.hpp"
#include "gen/random.hpp"

namespace cb::micro {

inline std::vector<PreparedRay> rays_near_origin(uint64_t seed, int count) {
  gen::SplitMix64 g(seed);
  std::vector<PreparedRay> out;
  while (int(out.size()) < count) {
    Vec3 o(float(g.uniform(-1, 1)), float(g.uniform(-1, 1)), float(g.uniform(-1, 1)));
    if (glm::dot(o, o) > 1.0f || glm::dot(o, o) < 0.01f) continue;
    o = 4.0f * glm::normalize(o);
    const Vec3 target(float(g.uniform(-1.5, 1.5)), float(g.uniform(-1.5, 1.5)),
                      float(g.uniform(-1.5, 1.5)));
    Ray r;
    r.org = o;
    r.dir = glm::normalize(target - o);
    out.emplace_back(r);
  }
  return out;
}

}  // namespace cb::micro
