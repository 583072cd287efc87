// The generator table: names, descriptions and size meanings for `cullbench gen --help` and the
// harness, and the dispatch that checks the primitive kind before a generator runs.
#include "gen/generators.hpp"

#include <algorithm>

#include "core/error.hpp"
#include "gen/generator_kit.hpp"

namespace cb {

namespace {

using Make = Scene (*)(const GeneratorOptions&);

struct Entry {
  GeneratorInfo info;
  Make make;
};

const std::vector<Entry>& entries() {
  static const std::vector<Entry> table = {
      {{"balls",
        "SPD sphereflake: a sphere with nine children of one third the radius, recursively, "
        "on a ground quad; identical to SPD's balls -s SIZE",
        "recursion level 1..7: (9^(s+1)-1)/8 spheres + 1 polygon (4: 7,382 primitives)",
        {"sphere"}},
       gen::make_balls},
      {{"tetra",
        "SPD tetra: Sierpinski tetrahedral pyramid of triangles; identical to SPD's tetra -s SIZE",
        "recursion level 1..10: 4^s triangles (6: 4,096)",
        {"polygon", "triangle"}},
       gen::make_tetra},
      {{"uniform",
        "N random primitives uniformly in the box [-1,1]^3, sized so the occupied volume "
        "stays about 10% as N grows; mixed diffuse, mirror and glass materials",
        "number of primitives 1..2e7",
        {"sphere", "triangle"}},
       gen::make_uniform},
      {{"clustered",
        "N random primitives in about N^(1/3) Gaussian clusters of unequal population and "
        "spread inside [-1,1]^3; mixed materials",
        "number of primitives 1..2e7",
        {"sphere", "triangle"}},
       gen::make_clustered},
      {{"stadium",
        "teapot in a stadium: a dense object about 2 units across in a 200x200x50 room "
        "(floor and four walls), the case that defeats uniform grids",
        "density level 1..7: a sphereflake of that level (sphere), or an icosphere of "
        "subdivision level+2 (triangle: 20*4^(s+2) triangles); plus 5 room polygons",
        {"sphere", "triangle"}},
       gen::make_stadium},
      {{"terrain",
        "fractal (fBm value-noise) height field over [-1,1]^2 with a reflective water plane",
        "about N triangles, 2..2e7: an n x n grid, n = round(sqrt(N/2)), 2n^2 triangles "
        "(+1 water polygon)",
        {"triangle", "patch"}},
       gen::make_terrain},
      {{"icosphere",
        "closed, watertight glass icosphere of radius 1 (shared vertices bit-identical); "
        "for stability tests that shoot rays from inside",
        "subdivision level 0..9: 20*4^s triangles",
        {"triangle", "patch"}},
       gen::make_icosphere},
      {{"cube-mesh",
        "closed, watertight glass cube [-1,1]^3 of triangles (shared vertices bit-identical)",
        "quads per edge 1..1000: 12*s^2 triangles",
        {"triangle"}},
       gen::make_cube_mesh},
      {{"tree",
        "a recursively branching tree of open cones (branches) with spheres at the joints "
        "and leaves, on a ground quad, after SPD's tree; the sphere- and cone-heavy scene",
        "recursion depth 0..9: (4^(s+1)-1)/3 cones, as many spheres, + 1 polygon "
        "(6: 10,923 primitives)",
        {"cone"}},
       gen::make_tree},
  };
  return table;
}

std::string joined(const std::vector<std::string>& names) {
  std::string s;
  for (const std::string& n : names) s += (s.empty() ? "" : ", ") + n;
  return s;
}

}  // namespace

const std::vector<GeneratorInfo>& generator_list() {
  static const std::vector<GeneratorInfo> list = [] {
    std::vector<GeneratorInfo> l;
    for (const Entry& e : entries()) l.push_back(e.info);
    return l;
  }();
  return list;
}

Scene generate(const std::string& name, const GeneratorOptions& options) {
  const auto& table = entries();
  const auto it =
      std::find_if(table.begin(), table.end(), [&](const Entry& e) { return e.info.name == name; });
  if (it == table.end()) {
    std::vector<std::string> names;
    for (const Entry& e : table) names.push_back(e.info.name);
    throw UsageError("gen: unknown generator '" + name + "' (known: " + joined(names) + ")");
  }
  const auto& kinds = it->info.primitives;
  if (!options.primitive.empty() &&
      std::find(kinds.begin(), kinds.end(), options.primitive) == kinds.end())
    throw UsageError("gen " + name + ": unknown primitive kind '" + options.primitive +
                     "' (offers: " + joined(kinds) + ")");
  return it->make(options);
}

}  // namespace cb
