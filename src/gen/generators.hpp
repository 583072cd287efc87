// The scene generators behind `cullbench gen` and the harness's built-in scenes: one name plus
// a size factor (density), a seed and a primitive kind give the same Scene bit for bit on every
// run. Each generator lives in its own file; this header is the whole public surface.
//
// Size meaning and limits (a larger size is a UsageError naming the limit: it would need
// gigabytes of memory):
//   balls      recursion level as SPD's -s, 1..7: (9^(s+1)-1)/8 spheres + 1 floor polygon
//   tetra      recursion level as SPD's -s, 1..10: 4^s triangles
//   uniform    number of primitives, 1..2e7
//   clustered  number of primitives, 1..2e7
//   stadium    density level of the object, 1..7 (sphereflake level, or icosphere level + 2)
//   terrain    about N triangles, 2..2e7: 2·round(sqrt(N/2))² triangles + 1 water polygon
//   icosphere  subdivision level of a closed mesh, 0..9: 20·4^s triangles
//   cube-mesh  quads per cube edge of a closed mesh, 1..1000: 12·s² triangles
//   tree       recursion depth of the branching, 0..9: (4^(s+1)-1)/3 cones, as many spheres,
//              + 1 ground polygon (6: 10,923 primitives)
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "scene/scene.hpp"

namespace cb {

struct GeneratorOptions {
  double size = 1;
  uint64_t seed = 1;
  std::string primitive = "";  // "" = the generator's default (first listed) primitive kind
};

struct GeneratorInfo {
  std::string name, description, size_meaning;
  // The accepted GeneratorOptions::primitive values; [0] is the default.
  std::vector<std::string> primitives;
};

const std::vector<GeneratorInfo>& generator_list();

// Throws UsageError on an unknown name, a size that is not finite, not an integer or out of the
// generator's range, or a primitive kind the generator does not offer.
Scene generate(const std::string& name, const GeneratorOptions& options);

}  // namespace cb
