// `cullbench radiosity SCENE -o solution.json [--accel NAME] [--param k=v ...] [--patches N]
// [--patch-area A] [--max-patches N] [--rays K] [--hemicube R] [--solver auto|gauss-seidel|progressive]
// [--tolerance X] [--max-iterations N] [--max-shots N] [--max-matrix-mb N] [--no-ambient]
// [--threads N] [--no-count] [--stats F] [--max-prims N] [--max-file-mb N]`:
// meshes the scene, computes form factors through the strategy, solves, and saves the solution
// that `render --radiosity` renders any view from.
#include <chrono>
#include <iostream>
#include <memory>

#include <tbb/global_control.h>
#include <tbb/info.h>

#include "commands.hpp"
#include "limit_options.hpp"
#include "param_flags.hpp"
#include "accel/registry.hpp"
#include "core/error.hpp"
#include "io/atomic_write.hpp"
#include "io/scene_io.hpp"
#include "radiosity/solution_file.hpp"
#include "render/effects_plan.hpp"

namespace cb {

CommandRunner setup_radiosity(CLI::App& sub) {
  struct Options {
    std::string scene, accel = "bvh", output, stats, solver = "auto";
    std::vector<std::string> params;
    MeshOptions mesh;
    FormFactorOptions ff;
    SolveOptions solve;
    int threads = 0;
    bool no_count = false, no_ambient = false;
    SceneLimits limits;
  };
  auto o = std::make_shared<Options>();
  sub.add_option("scene", o->scene, "scene file (.nff, .json, .obj)")->required();
  sub.add_option("-o,--output", o->output, "solution file to write (JSON)")->required();
  add_limit_options(sub, o->limits);
  sub.add_option("--accel", o->accel, "strategy for the visibility rays (see `cullbench accels`)");
  sub.add_option("--param", o->params, "strategy parameter name=value (repeatable)");
  sub.add_option("--patches", o->mesh.patches, "target patch count (sets the patch area)")
      ->capture_default_str();
  sub.add_option("--patch-area", o->mesh.patch_area, "target patch area (overrides --patches)");
  sub.add_option("--max-patches", o->mesh.max_patches, "refuse meshes with more patches")
      ->capture_default_str();
  sub.add_option("--rays", o->ff.rays, "visibility rays per form factor")->capture_default_str();
  sub.add_option("--hemicube", o->ff.hemicube,
                 "form factors by hemicubes of this resolution (even; 0: ray casting; the "
                 "zbuffer strategy draws them from its item buffer)")
      ->capture_default_str();
  sub.add_option("--solver", o->solver, "auto, gauss-seidel or progressive")->capture_default_str();
  sub.add_option("--tolerance", o->solve.tolerance,
                 "stop at this residual (Gauss-Seidel: change / brightest; progressive: unshot / "
                 "emitted power)")
      ->capture_default_str();
  sub.add_option("--max-iterations", o->solve.max_iterations, "Gauss-Seidel sweeps at most")
      ->capture_default_str();
  sub.add_option("--max-shots", o->solve.max_shots, "progressive shots at most (0: 50 per patch)")
      ->capture_default_str();
  sub.add_option("--max-matrix-mb", o->solve.max_matrix_mb,
                 "refuse a full form-factor matrix larger than this")
      ->capture_default_str();
  sub.add_flag("--no-ambient", o->no_ambient, "progressive: leave out the ambient estimate");
  sub.add_option("--threads", o->threads, "threads (0: all)");
  sub.add_flag("--no-count", o->no_count, "timing variant of the strategy: count rays only");
  sub.add_option("--stats", o->stats, "write the counts and times as JSON");
  return [o] {
    using Clock = std::chrono::steady_clock;
    const nlohmann::json params = params_from_flags(o->params);
    find_strategy(o->accel);
    check_mesh_options(o->mesh);
    o->solve.kind = solver_from_name(o->solver);
    o->solve.count = !o->no_count;
    o->solve.ambient = !o->no_ambient;
    check_solve_options(o->solve);
    check_form_factor_options(o->ff);
    if (o->threads < 0) throw UsageError("--threads must be >= 0");
    std::unique_ptr<tbb::global_control> limit;
    if (o->threads > 0)
      limit = std::make_unique<tbb::global_control>(tbb::global_control::max_allowed_parallelism,
                                                    std::size_t(o->threads));
    const auto t0 = Clock::now();
    const Scene scene = load_scene(o->scene, o->limits);
    refuse_motion(scene, o->scene);
    const PrimitiveSet prims(scene);
    const auto strategy = strategy_from_flags(o->accel, params, prims);
    const auto t1 = Clock::now();
    // The mesher's and solver's complaints are about the scene: they name its file.
    const auto about_scene = [&](auto&& f) {
      try {
        return f();
      } catch (const InputError& e) {
        throw InputError(o->scene + ": " + e.what());
      }
    };
    const Mesh mesh = about_scene([&] { return mesh_scene(scene, o->mesh); });
    const auto t2 = Clock::now();
    const RadiosityResult r =
        about_scene([&] { return solve_radiosity(scene, mesh, *strategy, o->ff, o->solve); });

    SavedSolution saved;
    saved.scene_name = o->scene;
    saved.primitives = scene.primitive_count();
    saved.fingerprint = scene_fingerprint(scene);
    saved.mesh = o->mesh;
    saved.patches = mesh.patches.size();
    saved.rays = o->ff.rays;
    saved.hemicube = o->ff.hemicube;
    saved.accel = o->accel;
    saved.params = strategy->info().value("params", params);
    saved.solver = solver_name(r.solver);
    saved.iterations = r.iterations;
    saved.residual = r.residual;
    saved.tolerance = o->solve.tolerance;
    saved.converged = r.converged;
    saved.ambient = r.ambient;
    saved.radiance = r.radiance;
    write_file_atomically(o->output, solution_json(saved));

    const auto ms_between = [](Clock::time_point a, Clock::time_point b) {
      return std::chrono::duration<double, std::milli>(b - a).count();
    };
    const Counters total = r.counters.total();
    nlohmann::json stats = {
        {"scene", o->scene},
        {"accel", o->accel},
        {"params", saved.params},
        {"threads", o->threads > 0 ? o->threads : tbb::info::default_concurrency()},
        {"patches", mesh.patches.size()},
        {"light_patches", mesh.patches.size() - mesh.light_patches_begin},
        {"patch_area", mesh.target_area},
        {"rays_per_form_factor", o->ff.rays},
        {"hemicube", o->ff.hemicube},
        {"solver",
         {{"kind", saved.solver}, {"iterations", r.iterations}, {"residual", r.residual},
          {"converged", r.converged}, {"tolerance", o->solve.tolerance}}},
        {"time", {{"input_build_ms", ms_between(t0, t1)},
                  {"mesh_ms", ms_between(t1, t2)}, {"form_factor_ms", r.form_factor_ms}, {"solve_ms", r.solve_ms}}},
        {"counters", total},
        {"by_query", r.counters}};
    if (!o->stats.empty()) write_file_atomically(o->stats, stats.dump(2) + "\n");
    std::cout << "radiosity: " << mesh.patches.size() << " patches ("
              << mesh.patches.size() - mesh.light_patches_begin << " on area lights), "
              << saved.solver << " " << r.iterations
              << (r.solver == SolverKind::gauss_seidel ? " sweeps" : " shots") << ", residual "
              << r.residual << (r.converged ? "" : " (not converged)") << "\n"
              << "rays: formfactor " << total[Counter::formfactor] << ", shadow "
              << total[Counter::shadow] << "; tests " << total.prim_tests() + total.bound_tests()
              << "\n"
              << "time: form factors " << r.form_factor_ms << " ms, solve " << r.solve_ms << " ms\n"
              << "wrote " << o->output << "\n";
    return 0;
  };
}

}  // namespace cb
