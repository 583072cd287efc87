// `cullbench gen NAME --size N [--seed S] [--prim KIND] [-o file.nff|.json]`: a generated scene.
#include <iostream>
#include <memory>

#include "commands.hpp"
#include "core/error.hpp"
#include "gen/generators.hpp"
#include "io/nff.hpp"
#include "io/scene_io.hpp"

namespace cb {

CommandRunner setup_gen(CLI::App& sub) {
  struct Options {
    std::string name, output, primitive;
    double size = 1;
    uint64_t seed = 1;
    bool list = false;
  };
  auto o = std::make_shared<Options>();
  std::string names;
  for (const auto& g : generator_list()) names += (names.empty() ? "" : ", ") + g.name;
  sub.add_option("name", o->name, "generator: " + names);
  sub.add_option("--size", o->size, "size factor (density); see --list");
  sub.add_option("--seed", o->seed, "random seed (generators that use one)");
  sub.add_option("--prim", o->primitive, "primitive kind, where the generator offers a choice");
  sub.add_option("-o,--output", o->output, "output file (.nff or .json); default: NFF on stdout");
  sub.add_flag("--list", o->list, "list the generators and what their size means");
  return [o] {
    if (o->list) {
      for (const auto& g : generator_list()) {
        std::cout << g.name << " — " << g.description << "\n    size: " << g.size_meaning;
        if (g.primitives.size() > 1) {
          std::cout << "\n    --prim:";
          for (const auto& p : g.primitives) std::cout << " " << p;
        }
        std::cout << "\n";
      }
      return 0;
    }
    if (o->name.empty()) throw UsageError("gen: a generator name is required (see --list)");
    const Scene scene = generate(o->name, {o->size, o->seed, o->primitive});
    if (o->output.empty()) {
      std::cout << write_nff(scene);
    } else {
      save_scene(scene, o->output);
    }
    return 0;
  };
}

}  // namespace cb
