// `cullbench build SCENE [--accel NAME] [--param k=v ...] [--quality] [--json]`: builds a
// strategy on a scene and prints its info() — nodes, bytes, depth, build time, SAH cost, cells
// per primitive, and with --quality the metrics a build leaves out (a BVH's end-point
// overlap) — without tracing any ray.
#include <iostream>
#include <memory>

#include "commands.hpp"
#include "param_flags.hpp"
#include "io/scene_io.hpp"
#include "accel/registry.hpp"

namespace cb {

CommandRunner setup_build(CLI::App& sub) {
  struct Options {
    std::string scene, accel = "bvh";
    std::vector<std::string> params;
    bool json = false, quality = false;
  };
  auto o = std::make_shared<Options>();
  sub.add_option("scene", o->scene, "scene file (.nff, .json, .obj)")->required();
  sub.add_option("--accel", o->accel, "strategy (see `cullbench accels`)");
  sub.add_option("--param", o->params, "strategy parameter name=value (repeatable)");
  sub.add_flag("--quality", o->quality,
               "also the quality metrics a build leaves out (bvh, bvh-sphere: end-point overlap, "
               "leaves, mean leaf size; accel/bvh/quality.hpp)");
  sub.add_flag("--json", o->json, "print info() as JSON (default: one line per field)");
  return [o] {
    const nlohmann::json params = params_from_flags(o->params);
    const StrategyEntry& entry = find_strategy(o->accel);
    if (o->quality && !entry.quality)
      throw UsageError("--quality: strategy '" + o->accel + "' has no quality metrics beyond its "
                       "info() (bvh and bvh-sphere have)");
    const Scene scene = load_scene(o->scene);
    const PrimitiveSet prims(scene);
    nlohmann::json info = strategy_from_flags(o->accel, params, prims)->info();
    if (o->quality) info.update(entry.quality(prims, params_of(entry, params)));
    if (o->json) {
      std::cout << info.dump(2) << "\n";
      return 0;
    }
    std::cout << o->scene << " (" << prims.size() << " primitives)\n";
    for (const auto& [k, v] : info.items()) std::cout << "  " << k << ": " << v.dump() << "\n";
    return 0;
  };
}

}  // namespace cb
