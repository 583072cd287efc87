// Test helper: is a set of triangles a closed, consistently oriented mesh whose neighbours share
// bit-identical vertices? Every directed edge a->b (vertices compared by their bits) must occur
// exactly once and its reverse b->a exactly once.
#pragma once

#include <array>
#include <bit>
#include <map>
#include <string>
#include <vector>

#include "scene/scene.hpp"

namespace cb::test {

// "" when closed, else a description of the first offending edge.
inline std::string closed_mesh_problem(const std::vector<Triangle>& triangles) {
  using Key = std::array<uint32_t, 6>;
  auto bits = [](Vec3 a, Vec3 b) {
    return Key{std::bit_cast<uint32_t>(a.x), std::bit_cast<uint32_t>(a.y),
               std::bit_cast<uint32_t>(a.z), std::bit_cast<uint32_t>(b.x),
               std::bit_cast<uint32_t>(b.y), std::bit_cast<uint32_t>(b.z)};
  };
  std::map<Key, int> directed;
  for (const Triangle& t : triangles)
    for (int k = 0; k < 3; ++k) ++directed[bits(t.v[k], t.v[(k + 1) % 3])];
  for (const auto& [edge, uses] : directed) {
    if (uses != 1) return "a directed edge is used " + std::to_string(uses) + " times";
    const Key reverse{edge[3], edge[4], edge[5], edge[0], edge[1], edge[2]};
    const auto it = directed.find(reverse);
    if (it == directed.end()) return "an edge has no neighbour with bit-identical vertices";
  }
  return "";
}

}  // namespace cb::test
