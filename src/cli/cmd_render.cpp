// `cullbench render SCENE [--accel NAME] [--param k=v ...] [--res W H] [--spd] [--max-depth N]
// [--cutoff X] [--threads N] [-o image.png] [--stats stats.json] [--depth F] [--prim-id F]
// [--heat F] [--no-count] [--integrator whitted|distributed|path] [--spp N] [--light-samples N]
// [--uniform] [--disable EFFECT ...] [--reference IMAGE] [--max-prims N] [--max-file-mb N]
// [--max-pixels N] [--radiosity SOLUTION [--radiosity-flat]]`:
// one render, its counts printed and optionally saved; with a reference image, its error too.
#include <chrono>
#include <iostream>
#include <memory>
#include <optional>

#include <tbb/global_control.h>
#include <tbb/info.h>

#include "commands.hpp"
#include "param_flags.hpp"
#include "limit_options.hpp"
#include "render_options.hpp"
#include "core/error.hpp"
#include "io/atomic_write.hpp"
#include "io/scene_io.hpp"
#include "accel/registry.hpp"
#include "render/effects_plan.hpp"
#include "render/image_error.hpp"
#include "render/render.hpp"
#include "radiosity/radiance_field.hpp"
#include "radiosity/solution_file.hpp"
#include "run_stats.hpp"

namespace cb {
namespace {

// --res must give two positive sides, and it and --reflection-map-width stay within
// --max-pixels, so that no flag can size an allocation the machine cannot make (the scene's
// own resolution, used without --res, is checked once the scene is read).
void check_image_flags(const std::vector<int>& res, const RenderSettings& s,
                       const SceneLimits& limits) {
  if (res.size() == 2) {
    if (res[0] <= 0 || res[1] <= 0)
      throw UsageError("--res: width and height must both be positive (got " +
                       std::to_string(res[0]) + " " + std::to_string(res[1]) + ")");
    const std::string excess = pixel_excess(uint64_t(res[0]), uint64_t(res[1]), limits);
    if (!excess.empty()) throw UsageError("--res: " + excess);
  }
  if (s.reflection_map_width >= 2) {
    const uint64_t w = uint64_t(s.reflection_map_width);
    const std::string excess = pixel_excess(w, w / 2, limits);
    if (!excess.empty()) throw UsageError("--reflection-map-width: a map of " + excess);
  }
}

}  // namespace

CommandRunner setup_render(CLI::App& sub) {
  struct Options {
    std::string scene, accel = "bvh", output, stats, depth, prim_id, heat, reference, radiosity;
    bool radiosity_flat = false;
    std::vector<std::string> params;
    std::vector<int> res;
    RenderSettings settings;  // the flags of render_options, and the rest filled in below
    SceneLimits limits;
  };
  auto o = std::make_shared<Options>();
  sub.add_option("scene", o->scene, "scene file (.nff, .json, .obj)")->required();
  add_limit_options(sub, o->limits);
  add_pixel_limit_option(sub, o->limits);
  sub.add_option("--accel", o->accel, "strategy (see `cullbench accels`)");
  sub.add_option("--param", o->params, "strategy parameter name=value (repeatable)");
  sub.add_option("--res", o->res, "image size W H (default: the scene's; SPD mode 512 512)")
      ->expected(2);
  add_render_setting_options(sub, o->settings);
  sub.add_option("-o,--output", o->output, "image file (format by extension)");
  sub.add_option("--stats", o->stats, "write the counts and times as JSON");
  sub.add_option("--depth", o->depth, "write the eye-ray depth image");
  sub.add_option("--prim-id", o->prim_id, "write the primitive-id image");
  sub.add_option("--heat", o->heat, "write the per-pixel intersection-test heat map");
  sub.add_option("--reference", o->reference, "reference image: report the error against it");
  sub.add_option("--radiosity", o->radiosity,
                 "solution of `cullbench radiosity`: its diffuse light, with highlights, mirrors "
                 "and refraction traced (Whitted)");
  sub.add_flag("--radiosity-flat", o->radiosity_flat,
               "with --radiosity: one value per patch, not interpolated");
  return [o] {
    using Clock = std::chrono::steady_clock;
    const nlohmann::json params = params_from_flags(o->params);
    find_strategy(o->accel);  // a bad name fails before the scene is read
    check_image_flags(o->res, o->settings, o->limits);  // so do image sizes out of bounds
    const auto t0 = Clock::now();
    const Scene scene = load_scene(o->scene, o->limits);
    refuse_motion(scene, o->scene);
    if (o->res.empty() && !o->settings.spd) check_pixel_count(scene, o->scene, o->limits);
    const PrimitiveSet prims(scene);
    const auto t1 = Clock::now();
    const auto strategy = strategy_from_flags(o->accel, params, prims);
    const auto t2 = Clock::now();

    RenderSettings s = o->settings;
    if (o->res.size() == 2) s.width = o->res[0], s.height = o->res[1];
    s.depth_image = !o->depth.empty();
    s.prim_image = !o->prim_id.empty();
    s.heat_image = !o->heat.empty();
    std::optional<Image> reference;
    if (!o->reference.empty()) reference = read_image(o->reference);  // fail before rendering
    for (const std::string* out : {&o->output, &o->depth, &o->prim_id, &o->heat})
      if (!out->empty()) check_image_output(*out);  // so does an output no writer can write
    if (s.threads < 0) throw UsageError("--threads must be >= 0");
    if (o->radiosity_flat && o->radiosity.empty())
      throw UsageError("--radiosity-flat: needs --radiosity");
    std::optional<SavedSolution> solution;
    std::optional<Mesh> mesh;
    std::optional<RadianceField> field;
    if (!o->radiosity.empty()) {
      solution = read_solution(o->radiosity);
      mesh = mesh_for_solution(scene, *solution, o->radiosity);
      field.emplace(scene, *mesh, solution->radiance, !o->radiosity_flat);
      s.diffuse_radiance = &*field;
    }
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
    stats.settings = with_spd_rules(s);
    stats.counters = r.counters;
    stats.by_query = r.by_query;
    stats.nonfinite = r.nonfinite;

    if (!o->output.empty()) write_image(r.image, o->output);
    if (r.depth) write_image(*r.depth, o->depth);
    if (r.prim_id) write_image(*r.prim_id, o->prim_id);
    if (r.heat) write_image(*r.heat, o->heat);
    nlohmann::json j = to_json(stats);
    if (solution) j["radiosity"] = {{"solution", o->radiosity}, {"patches", solution->patches}};
    if (reference) {
      const ImageError e = image_error(r.image, *reference);
      j["error"] = to_json(e);
      std::cout << "error: rmse " << e.rmse << ", rel_mse " << e.rel_mse << ", psnr " << e.psnr
                << " dB, worst " << e.worst << " at (" << e.worst_x << ", " << e.worst_y << ")\n";
    }
    if (!o->stats.empty()) write_file_atomically(o->stats, j.dump(2) + "\n");
    print_summary(std::cout, stats);
    return 0;
  };
}

}  // namespace cb
