// `cullbench render SCENE [--accel NAME] [--param k=v ...] [--res W H] [--spd] [--max-depth N]
// [--cutoff X] [--threads N] [-o image.png] [--stats stats.json] [--depth F] [--prim-id F]
// [--heat F] [--no-count] [--max-prims N] [--max-file-mb N]`: one render, its counts printed and
// optionally saved.
#include <chrono>
#include <iostream>
#include <memory>

#include <tbb/global_control.h>
#include <tbb/info.h>

#include "commands.hpp"
#include "limit_options.hpp"
#include "core/error.hpp"
#include "io/atomic_write.hpp"
#include "io/scene_io.hpp"
#include "registry.hpp"
#include "render/render.hpp"
#include "run_stats.hpp"

namespace cb {

CommandRunner setup_render(CLI::App& sub) {
  struct Options {
    std::string scene, accel = "bvh", output, stats, depth, prim_id, heat;
    std::vector<std::string> params;
    std::vector<int> res;
    bool spd = false, no_count = false;
    int max_depth = 5, threads = 0;
    float cutoff = 0.0f;
    SceneLimits limits;
  };
  auto o = std::make_shared<Options>();
  sub.add_option("scene", o->scene, "scene file (.nff, .json, .obj)")->required();
  add_limit_options(sub, o->limits);
  sub.add_option("--accel", o->accel, "strategy (see `cullbench accels`)");
  sub.add_option("--param", o->params, "strategy parameter name=value (repeatable)");
  sub.add_option("--res", o->res, "image size W H (default: the scene's; SPD mode 512 512)")
      ->expected(2);
  sub.add_flag("--spd", o->spd, "SPD standard mode: corner rays, depth 5, no cutoff");
  sub.add_option("--max-depth", o->max_depth, "deepest ray traced (eye ray = 1)");
  sub.add_option("--cutoff", o->cutoff, "adaptive depth control threshold");
  sub.add_option("--threads", o->threads, "worker threads (0 = all)");
  sub.add_option("-o,--output", o->output, "image file (format by extension)");
  sub.add_option("--stats", o->stats, "write the counts and times as JSON");
  sub.add_option("--depth", o->depth, "write the eye-ray depth image");
  sub.add_option("--prim-id", o->prim_id, "write the primitive-id image");
  sub.add_option("--heat", o->heat, "write the per-pixel intersection-test heat map");
  sub.add_flag("--no-count", o->no_count, "time the non-counting variant (no test counts)");
  return [o] {
    using Clock = std::chrono::steady_clock;
    nlohmann::json params = nlohmann::json::object();
    for (const std::string& p : o->params) parse_param_assignment(p, params);
    find_strategy(o->accel);  // a bad name fails before the scene is read
    const auto t0 = Clock::now();
    const Scene scene = load_scene(o->scene, o->limits);
    const PrimitiveSet prims(scene);
    const auto t1 = Clock::now();
    const auto strategy = make_strategy(o->accel, params, prims);
    const auto t2 = Clock::now();

    RenderSettings s;
    if (o->res.size() == 2) s.width = o->res[0], s.height = o->res[1];
    s.spd = o->spd;
    s.max_depth = o->max_depth;
    s.cutoff = o->cutoff;
    s.threads = o->threads;
    s.count = !o->no_count;
    s.depth_image = !o->depth.empty();
    s.prim_image = !o->prim_id.empty();
    s.heat_image = !o->heat.empty();
    if (s.threads < 0) throw UsageError("--threads must be >= 0");
    std::unique_ptr<tbb::global_control> limit;
    if (s.threads > 0)
      limit = std::make_unique<tbb::global_control>(tbb::global_control::max_allowed_parallelism,
                                                    std::size_t(s.threads));
    const RenderResult r = render(scene, *strategy, s);

    RunStats stats;
    stats.scene = o->scene;
    stats.input_ms = std::chrono::duration<double, std::milli>(t1 - t0).count();
    stats.build_ms = std::chrono::duration<double, std::milli>(t2 - t1).count();
    stats.render_ms = r.render_ms;
    stats.threads = s.threads > 0 ? s.threads : tbb::info::default_concurrency();
    stats.strategy_info = strategy->info();
    stats.accel = o->accel;
    stats.params = stats.strategy_info.value("params", params);
    stats.width = r.image.width;
    stats.height = r.image.height;
    stats.spd = s.spd;
    stats.max_depth = s.spd ? 5 : s.max_depth;
    stats.cutoff = s.spd ? 0.0f : s.cutoff;
    stats.counting = s.count;
    stats.counters = r.counters;
    stats.nonfinite = r.nonfinite;

    if (!o->output.empty()) write_image(r.image, o->output);
    if (r.depth) write_image(*r.depth, o->depth);
    if (r.prim_id) write_image(*r.prim_id, o->prim_id);
    if (r.heat) write_image(*r.heat, o->heat);
    if (!o->stats.empty()) write_file_atomically(o->stats, to_json(stats).dump(2) + "\n");
    print_summary(std::cout, stats);
    return 0;
  };
}

}  // namespace cb
