#include "commands.hpp"

namespace cb {

const std::vector<CommandSpec>& command_list() {
  static const std::vector<CommandSpec> list = {
      {"render", "render a scene with a strategy and print its ray and test counts", setup_render},
      {"info", "describe a scene: primitives, bounds, lights, materials, effects plan", setup_info},
      {"build", "build a strategy on a scene and print its figures (no rays)", setup_build},
      {"gen", "write a generated scene (NFF or JSON)", setup_gen},
      {"accels", "list the strategies with their parameters and defaults", setup_accels},
      {"sweep", "run an experiment file: every cell as a Google Benchmark, counts and times", setup_sweep},
      {"radiosity", "solve a scene's diffuse interreflection and save the solution", setup_radiosity},
      {"check", "recompute the golden counts and report every counter that moved", setup_check},
  };
  return list;
}

}  // namespace cb
