#include "harness/sweep.hpp"

#include <benchmark/benchmark.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <functional>
#include <map>
#include <stdexcept>

#include "core/progress.hpp"
#include "harness/cell_visitor.hpp"
#include "harness/journal.hpp"
#include "harness/median.hpp"
#include "harness/pass_clock.hpp"
#include "harness/results_files.hpp"
#include "accel/registry.hpp"

namespace cb {
namespace {

// Keeps the runs Google Benchmark reports for the one cell registered at a time.
class CollectingReporter : public benchmark::BenchmarkReporter {
 public:
  bool ReportContext(const Context&) override { return true; }
  void ReportRuns(const std::vector<Run>& runs) override { runs_.insert(runs_.end(), runs.begin(), runs.end()); }
  std::vector<Run> take() { return std::exchange(runs_, {}); }

 private:
  std::vector<Run> runs_;
};

// One run in the field layout of Google Benchmark's JSONReporter.
nlohmann::json run_json(const benchmark::BenchmarkReporter::Run& run) {
  nlohmann::json j = {
      {"name", run.benchmark_name()},
      {"family_index", run.family_index},
      {"per_family_instance_index", run.per_family_instance_index},
      {"run_name", run.run_name.str()},
      {"run_type", run.run_type == benchmark::BenchmarkReporter::Run::RT_Aggregate ? "aggregate" : "iteration"},
      {"repetitions", run.repetitions},
      {"threads", run.threads},
  };
  if (run.run_type == benchmark::BenchmarkReporter::Run::RT_Aggregate) {
    j["aggregate_name"] = run.aggregate_name;
    j["aggregate_unit"] = run.aggregate_unit == benchmark::kPercentage ? "percentage" : "time";
  } else {
    j["repetition_index"] = run.repetition_index;
  }
  j["iterations"] = run.iterations;
  j["real_time"] = run.GetAdjustedRealTime();
  j["cpu_time"] = run.GetAdjustedCPUTime();
  j["time_unit"] = benchmark::GetTimeUnitString(run.time_unit);
  for (const auto& [name, c] : run.counters) j[name] = c.value;
  return j;
}

// Median, extremes and spread of the repetitions' per-pass times on the cell's clock.
nlohmann::json time_summary(const std::vector<benchmark::BenchmarkReporter::Run>& runs, bool cpu_clock) {
  std::vector<double> ms;
  int64_t iterations = 0;
  for (const auto& r : runs)
    if (r.run_type == benchmark::BenchmarkReporter::Run::RT_Iteration) {
      // The unit is milliseconds (set at registration).
      ms.push_back(cpu_clock ? r.GetAdjustedCPUTime() : r.GetAdjustedRealTime());
      iterations += r.iterations;
    }
  if (ms.empty()) return nullptr;
  std::vector<double> sorted = ms;
  std::sort(sorted.begin(), sorted.end());
  const std::size_t n = sorted.size();
  const double median = median_of(sorted);
  double mean = 0, var = 0;
  for (double v : ms) mean += v / double(n);
  for (double v : ms) var += (v - mean) * (v - mean);
  return {{"median_ms", median},       {"min_ms", sorted.front()},
          {"max_ms", sorted.back()},   {"mean_ms", mean},
          {"stddev_ms", n > 1 ? std::sqrt(var / double(n - 1)) : 0.0},
          {"repetitions", n},          {"iterations", iterations},
          {"clock", cpu_clock ? "thread_cpu" : "wall"}};
}

// Counters per ray, the way the literature reports them, as Google Benchmark user counters.
void set_user_counters(benchmark::State& state, const nlohmann::json& record) {
  state.counters["build_ms"] = record.value("build_ms", 0.0);
  if (record.contains("bytes") && record["bytes"].is_number()) state.counters["bytes"] = record["bytes"].get<double>();
  state.counters["rays"] = double(record.value("rays", 0));
  if (!record.contains("counters")) return;
  const Counters c = record["counters"].get<Counters>();
  const double rays = std::max(1.0, double(record.value("rays", 0)));
  for (std::size_t i = 0; i < kCounterCount; ++i) {
    const CounterName n = counter_name(Counter(i));
    if (n.group == "tests" && c.value[i]) state.counters[std::string(n.name) + "_per_ray"] = double(c.value[i]) / rays;
  }
  state.counters["prim_tests_per_ray"] = double(c.prim_tests()) / rays;
  state.counters["bound_tests_per_ray"] = double(c.bound_tests()) / rays;
  state.counters["mismatches"] = double(record.value("mismatches", 0));
  state.counters["t_mismatches"] = double(record.value("t_mismatches", 0));
}

// A cell whose counting pass is done and whose timing pass is due; `strategy` and `rays`
// stay valid until its scene is done (visit_cells holds the builds).
struct TimedCell {
  Cell cell;
  nlohmann::json record;
  const Strategy* strategy = nullptr;
  const RaySet* rays = nullptr;
};

using Clock = std::chrono::steady_clock;

// Times a group of cells of one scene instance, workload and thread count in rounds: round k
// runs repetition k of every cell, in order, so each repetition of one strategy shares its
// load window with a repetition of every other (this shared machine's load moves single cells
// by tens of percent between minutes). A group of one cell is today's cell-by-cell timing.
// Each round registers every cell with Repetitions(1) and runs them in one
// RunSpecifiedBenchmarks call (registration order is run order): Google Benchmark still picks
// each repetition's iteration count by MinTime, and the round structure is ours, exact and
// observable — its own --benchmark_enable_random_interleaving is a process-wide flag that
// shuffles repetitions without rounds. The cost: no iteration count carried between
// repetitions, so each repetition re-estimates it (a few short runs more per repetition).
// Each run records "repetition_index" k of "repetitions" and "start_s", when its measured run
// began (seconds since `origin`), so the order is visible in the results.
void time_group(const Experiment& e, std::vector<TimedCell*>& group, Clock::time_point origin,
                const std::function<void(const std::string&)>& show) {
  if (group.empty()) return;
  const int threads = group.front()->cell.threads;
  const bool cpu_clock = times_on_cpu_clock(threads);
  TraceBuffers buffers;  // one ray set per group, so the cells can share the output buffers
  std::vector<std::vector<benchmark::BenchmarkReporter::Run>> runs(group.size());
  std::vector<nlohmann::json> gbench(group.size(), nlohmann::json::array());
  for (int k = 0; k < e.repetitions; ++k) {
    std::vector<double> started(group.size(), 0.0);  // the last (= measured) run's start
    for (std::size_t i = 0; i < group.size(); ++i) {
      const TimedCell& c = *group[i];
      benchmark::internal::Benchmark* b = benchmark::RegisterBenchmark(c.cell.name.c_str(),
                                   [&, i](benchmark::State& state) {
                                     show(c.cell.name + (group.size() > 1 || e.repetitions > 1
                                                             ? " rep " + std::to_string(k + 1) + "/" + std::to_string(e.repetitions)
                                                             : ""));
                                     started[i] = std::chrono::duration<double>(Clock::now() - origin).count();
                                     for (auto _ : state) {
                                       trace_timed(*c.strategy, *c.rays, threads, buffers);
                                       benchmark::DoNotOptimize(buffers.hits.data());
                                       benchmark::DoNotOptimize(buffers.blocked.data());
                                     }
                                     state.SetItemsProcessed(state.iterations() * int64_t(c.rays->ray_count()));
                                     set_user_counters(state, c.record);
                                   })
          ->Unit(benchmark::kMillisecond)
          ->MinTime(e.min_time)
          ->Repetitions(1);
      if (!cpu_clock) b->UseRealTime();
    }
    CollectingReporter reporter;
    benchmark::RunSpecifiedBenchmarks(&reporter, ".");
    benchmark::ClearRegisteredBenchmarks();
    for (const auto& run : reporter.take()) {
      std::size_t i = 0;
      while (i < group.size() && group[i]->cell.name != run.run_name.function_name) ++i;
      if (i == group.size()) throw std::logic_error("Google Benchmark reported an unknown run " + run.benchmark_name());
      nlohmann::json j = run_json(run);
      j["repetitions"] = e.repetitions;
      j["repetition_index"] = k;
      j["start_s"] = started[i];
      gbench[i].push_back(std::move(j));
      runs[i].push_back(run);
    }
  }
  for (std::size_t i = 0; i < group.size(); ++i) {
    group[i]->record["gbench"] = std::move(gbench[i]);
    group[i]->record["time"] = time_summary(runs[i], cpu_clock);
  }
}

// Count-only cells have no timing pass; their one "run" is the counting pass, so the JSON
// still has an entry per cell.
void count_only_run(const Cell& cell, nlohmann::json& record) {
  nlohmann::json run = {{"name", cell.name}, {"run_name", cell.name}, {"run_type", "iteration"},
                        {"repetitions", 1}, {"repetition_index", 0}, {"threads", 1}, {"iterations", 1},
                        {"real_time", record.value("count_ms", 0.0)}, {"cpu_time", record.value("count_ms", 0.0)},
                        {"time_unit", "ms"}, {"label", "counting pass"}};
  record["gbench"] = nlohmann::json::array({run});
}

class ProgressLine {
 public:
  explicit ProgressLine(std::size_t total) : total_(total), tty_(isatty(fileno(stderr))) {}
  ~ProgressLine() {
    if (tty_ && drawn_) std::fprintf(stderr, "\n");
  }
  void show(const std::string& current, std::size_t done) {
    if (!tty_) return;
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    std::fprintf(stderr, "\r%s\033[K", progress_line(current, done, total_, s).c_str());
    std::fflush(stderr);
    drawn_ = true;
  }

 private:
  std::size_t total_;
  bool tty_;
  bool drawn_ = false;
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
};

}  // namespace

void list_cells(const Experiment& e, const std::string& filter, std::ostream& out) {
  const CellPlan plan = expand_cells(e);
  const std::vector<Cell> cells = filter_cells(plan.cells, filter);
  for (const Cell& c : cells) {
    out << c.name;
    const std::string& skip = e.scenes[plan.scenes[c.scene].spec].skip_reason;
    if (!skip.empty()) out << "  (skipped: " << skip << ")";
    out << "\n";
  }
  out << cells.size() << " of " << plan.cells.size() << " cells (" << plan.scenes.size()
      << " scene instances, " << e.workloads.size() << " workloads, mode " << mode_name(e.mode) << ")\n";
}

SweepSummary run_sweep(const Experiment& e, const SweepOptions& options) {
  return run_sweep_cells(e, filter_cells(expand_cells(e).cells, options.filter), options);
}

SweepSummary run_sweep_cells(const Experiment& e, const std::vector<Cell>& selected, const SweepOptions& options) {
  const CellPlan plan = expand_cells(e);
  const std::filesystem::path dir = options.out_dir.empty() ? std::filesystem::path("results") / e.name
                                                            : options.out_dir;
  std::filesystem::create_directories(dir);
  Journal journal(dir / "journal.jsonl", e, options.resume);

  SweepSummary summary;
  summary.selected = selected.size();
  std::vector<Cell> todo;
  for (const Cell& c : selected) {
    if (journal.finished().count(c.name)) ++summary.resumed;
    else todo.push_back(c);
  }
  ProgressLine progress(selected.size());
  std::size_t done = summary.resumed;
  if (!todo.empty()) progress.show(todo.front().name, done);
  const auto show = [&](const std::string& current) { progress.show(current, done); };
  const Clock::time_point origin = Clock::now();
  const auto finish = [&](const nlohmann::json& record) {
    journal.append(record);
    progress.show(record["cell"].get<std::string>(), ++done);
  };
  const bool interleave = e.interleave && e.mode != Mode::count;
  // Interleaved: the scene's cells wait here, counted, until scene_done times them by group.
  std::vector<TimedCell> waiting;
  SceneHooks hooks;
  hooks.hold_builds = interleave;
  hooks.scene_done = [&] {
    std::map<std::pair<std::size_t, int>, std::vector<TimedCell*>> groups;  // (workload, threads)
    for (TimedCell& c : waiting) groups[{c.cell.workload, c.cell.threads}].push_back(&c);
    for (auto& [key, group] : groups) {
      time_group(e, group, origin, show);
      for (const TimedCell* c : group) finish(c->record);  // the group is done: on disk now
    }
    waiting.clear();
  };
  visit_cells(e, plan, todo, [&](const Cell& cell, nlohmann::json& record, const SceneWork* work,
                                 const BuiltStrategy* built) {
    show(cell.name);
    if (!built) return finish(record);
    ++summary.ran;
    TimedCell c{cell, std::move(record), built->strategy.get(), &work->ray_sets[cell.workload]};
    if (e.mode != Mode::time) count_cell(*c.strategy, *c.rays, cell.threads, e.repetitions, c.record);
    if (e.mode == Mode::count) {
      count_only_run(cell, c.record);
      return finish(c.record);
    }
    if (interleave) {
      waiting.push_back(std::move(c));
      return;
    }
    std::vector<TimedCell*> alone{&c};
    time_group(e, alone, origin, show);
    finish(c.record);
  }, hooks);
  SweepSummary end = finish_sweep(e, selected, journal.finished(), dir);
  end.selected = summary.selected, end.ran = summary.ran, end.resumed = summary.resumed;
  return end;
}

SweepSummary finish_sweep(const Experiment& e, const std::vector<Cell>& selected,
                          const std::map<std::string, nlohmann::json>& finished,
                          const std::filesystem::path& dir, const nlohmann::json& extra_context) {
  SweepSummary summary;
  for (const Cell& c : selected) {  // resumed cells too: a kept mismatch still fails the sweep
    const nlohmann::json& r = finished.at(c.name);
    if (r.value("status", "") == "skipped") ++summary.skipped;
    if (r.value("mismatches", 0) + r.value("t_mismatches", 0) == 0) continue;
    if (find_strategy(e.strategies[c.strategy].name).exact) {
      summary.exact_mismatching_cells.push_back(c.name);
    } else {
      ++summary.inexact_mismatching;
    }
  }
  std::vector<nlohmann::json> records;  // every journaled cell, also those outside the filter
  for (const auto& [name, r] : finished) records.push_back(r);
  std::sort(records.begin(), records.end(),
            [](const nlohmann::json& a, const nlohmann::json& b) { return a["index"] < b["index"]; });
  write_results(dir, e, std::move(records), extra_context);
  summary.json = dir / (e.name + ".json");
  summary.csv = dir / (e.name + ".csv");
  return summary;
}

}  // namespace cb
