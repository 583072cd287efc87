#include "harness/scene_work.hpp"

#include <algorithm>
#include <chrono>
#include <stdexcept>
#include <vector>

#include "harness/median.hpp"
#include "harness/pass_clock.hpp"
#include "harness/ray_sets.hpp"
#include "harness/scene_source.hpp"
#include "accel/registry.hpp"

namespace cb {
namespace {

double ms_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

std::unique_ptr<SceneWork> prepare_scene(const Experiment& e, const SceneInstance& instance) {
  auto w = std::make_unique<SceneWork>();
  w->scene = load_scene_instance(e, instance);
  w->prims = std::make_unique<PrimitiveSet>(w->scene);
  const auto reference = make_strategy(e.reference, nlohmann::json::object(), *w->prims);
  w->ray_sets = make_ray_sets(e.workloads, w->scene, *reference);
  return w;
}

BuiltStrategy build_cell_strategy(const Experiment& e, const Cell& cell, const PrimitiveSet& prims) {
  const StrategySpec& spec = e.strategies[cell.strategy];
  BuiltStrategy b;
  // Returns the build's wall-clock ms; the previous build's memory is the next one's.
  const auto build_once = [&] {
    b.strategy.reset();
    const auto t0 = std::chrono::steady_clock::now();
    b.strategy = make_strategy(spec.name, spec.variants[cell.variant], prims);
    return ms_since(t0);
  };
  if (e.build_warmup_ms > 0) {
    double spent = 0.0;
    do spent += build_once();
    while (spent < e.build_warmup_ms);
  }
  std::vector<double> ms;
  for (int k = 0; k < e.build_repetitions; ++k) ms.push_back(build_once());
  b.build_ms = median_of(ms);
  b.info = b.strategy->info();
  if (e.quality)
    if (const StrategyEntry& entry = find_strategy(spec.name); entry.quality)
      b.info.update(entry.quality(prims, params_of(entry, spec.variants[cell.variant])));
  return b;
}

nlohmann::json cell_identity(const Experiment& e, const CellPlan& plan, const Cell& cell,
                             const SceneWork* work) {
  const SceneInstance& si = plan.scenes[cell.scene];
  const SceneSpec& spec = e.scenes[si.spec];
  const StrategySpec& strat = e.strategies[cell.strategy];
  const WorkloadSpec& wl = e.workloads[cell.workload];
  nlohmann::json r;
  r["cell"] = cell.name;
  r["index"] = cell.index;
  r["scene"] = si.name;
  r["family"] = spec.family;
  r["size"] = si.size;
  r["strategy"] = strat.name;
  r["variant"] = cell.variant_text;
  r["params"] = params_of(find_strategy(strat.name), strat.variants[cell.variant]).json();
  r["workload"] = wl.name;
  r["threads"] = cell.threads;
  if (work) {
    r["primitives"] = work->prims->size();
    r["rays"] = work->ray_sets[cell.workload].ray_count();
  }
  return r;
}

std::string budget_skip_reason(const Experiment& e, const Cell& cell, const SceneWork& work) {
  if (e.max_prim_tests <= 0 || e.strategies[cell.strategy].name != "brute") return "";
  const double estimate = double(work.ray_sets[cell.workload].ray_count()) * double(work.prims->size());
  if (estimate <= e.max_prim_tests) return "";
  char buf[160];
  std::snprintf(buf, sizeof buf, "over budget: about %.3g primitive tests (rays x primitives) > max_prim_tests %.3g",
                estimate, e.max_prim_tests);
  return buf;
}

void count_cell(const Strategy& s, const RaySet& rays, int threads, int passes, nlohmann::json& record) {
  TraceBuffers out;
  std::vector<double> ms;
  Counters c;
  QueryCounters by_query;
  for (int i = 0; i < std::max(1, passes); ++i) {
    const double t0 = pass_clock_ms(threads);
    const Counters now = trace_counted(s, rays, threads, out);
    ms.push_back(pass_clock_ms(threads) - t0);
    if (i > 0 && !(now == c && out.render_by_query == by_query))
      throw std::logic_error("cell " + record.value("cell", std::string("?")) +
                             ": two counting passes counted differently (a determinism bug)");
    c = now;
    by_query = out.render_by_query;
  }
  record["count_ms"] = median_of(ms);
  record["counters"] = c;
  if (rays.render) record["counters_by_query"] = by_query;
  const Mismatches m = count_mismatches(rays, out);
  record["mismatches"] = m.prim;
  record["t_mismatches"] = m.t;
  if (!m.first.is_null()) record["first_mismatch"] = m.first;
}

nlohmann::json without_timings(nlohmann::json r) {
  for (const char* key : {"build_ms", "count_ms", "time", "gbench", "mrays_per_s", "speedup_brute",
                          "speedup_baseline", "count_overhead"})
    r.erase(key);
  if (r.contains("info")) r["info"].erase("build_ms");
  return r;
}

}  // namespace cb
