#include "harness/results_files.hpp"

#include <algorithm>
#include <map>
#include <sstream>

#include "core/query_counters.hpp"
#include "harness/run_context.hpp"
#include "io/atomic_write.hpp"

namespace cb {
namespace {

// Scene, workload and threads: the cells a speed-up compares side by side.
std::string row_key(const nlohmann::json& r) {
  return r["scene"].get<std::string>() + "|" + r["workload"].get<std::string>() + "|" +
         std::to_string(r["threads"].get<int>());
}

bool timed(const nlohmann::json& r) { return r.value("status", "") == "ok" && r.contains("time"); }
double median_ms(const nlohmann::json& r) { return r["time"]["median_ms"].get<double>(); }

std::string csv_field(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string out = "\"";
  for (char c : s) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

std::string str(const nlohmann::json& r, const char* key) {
  return csv_field(r.value(key, std::string()));
}

std::string num(const nlohmann::json& r, const char* key) {
  if (!r.contains(key) || !r[key].is_number()) return "";
  std::ostringstream s;
  s.precision(9);
  if (r[key].is_number_integer()) s << r[key].get<int64_t>();
  else s << r[key].get<double>();
  return s.str();
}

std::vector<std::string> counter_names() {
  std::vector<std::string> out;
  for (std::size_t i = 0; i < kCounterCount; ++i) out.emplace_back(counter_name(Counter(i)).name);
  return out;
}

}  // namespace

void add_derived_figures(const Experiment& e, std::vector<nlohmann::json>& records) {
  // The reference of a row is the strategy's first variant in cell order (its defaults when
  // the experiment lists them first).
  std::map<std::string, double> brute, baseline;
  for (const auto& r : records) {
    if (!timed(r)) continue;
    const std::string k = row_key(r);
    if (r["strategy"] == "brute" && !brute.count(k)) brute[k] = median_ms(r);
    if (r["strategy"] == e.baseline && !baseline.count(k)) baseline[k] = median_ms(r);
  }
  for (auto& r : records) {
    if (!timed(r)) continue;
    const double ms = median_ms(r);
    const std::string k = row_key(r);
    if (ms > 0) {
      r["mrays_per_s"] = r["rays"].get<double>() / (ms * 1e3);
      if (brute.count(k)) r["speedup_brute"] = brute[k] / ms;
      if (baseline.count(k)) r["speedup_baseline"] = baseline[k] / ms;
      if (r.contains("count_ms")) r["count_overhead"] = r["count_ms"].get<double>() / ms;
    }
  }
}

std::string results_csv(const std::vector<nlohmann::json>& records) {
  std::ostringstream out;
  const std::vector<std::string> counters = counter_names();
  out << "cell,scene,family,size,primitives,strategy,variant,workload,rays,threads,status,reason,"
         "build_ms,bytes,nodes,depth,sah_cost,epo,leaves,mean_leaf_size,time_ms,time_ms_min,time_ms_max,time_ms_stddev,repetitions,mrays_per_s,"
         "speedup_brute,speedup_baseline,count_ms,count_overhead,mismatches,t_mismatches,prim_tests_per_ray,"
         "bound_tests_per_ray,steps_per_ray";
  for (const auto& c : counters) out << "," << c;
  out << "\n";
  for (const auto& r : records) {
    out << str(r, "cell") << "," << str(r, "scene") << "," << str(r, "family") << "," << num(r, "size")
        << "," << num(r, "primitives") << "," << str(r, "strategy") << "," << str(r, "variant") << ","
        << str(r, "workload") << "," << num(r, "rays") << "," << num(r, "threads") << ","
        << str(r, "status") << "," << str(r, "reason") << "," << num(r, "build_ms") << ","
        << num(r, "bytes");
    // The built structure's shape, where its info() states it (sah_cost: BVHs and kd-tree;
    // epo and mean_leaf_size: BVHs in an experiment with "quality").
    const nlohmann::json info = r.value("info", nlohmann::json::object());
    for (const char* k : {"nodes", "depth", "sah_cost", "epo", "leaves", "mean_leaf_size"})
      out << "," << num(info, k);
    const nlohmann::json t = r.value("time", nlohmann::json::object());
    out << "," << num(t, "median_ms") << "," << num(t, "min_ms") << "," << num(t, "max_ms") << ","
        << num(t, "stddev_ms") << "," << num(t, "repetitions");
    for (const char* k : {"mrays_per_s", "speedup_brute", "speedup_baseline", "count_ms", "count_overhead",
                          "mismatches", "t_mismatches"})
      out << "," << num(r, k);
    if (r.contains("counters") && r.value("rays", 0) > 0) {
      Counters c = r["counters"].get<Counters>();
      const double rays = r["rays"].get<double>();
      const double steps = double(c[Counter::node] + c[Counter::leaf] + c[Counter::cell_step]);
      out << "," << double(c.prim_tests()) / rays << "," << double(c.bound_tests()) / rays << ","
          << steps / rays;
      for (std::size_t i = 0; i < kCounterCount; ++i) out << "," << c.value[i];
    } else {
      out << ",,,";
      for (std::size_t i = 0; i < kCounterCount; ++i) out << ",";
    }
    out << "\n";
  }
  return out.str();
}

std::string results_by_query_csv(const std::vector<nlohmann::json>& records) {
  std::ostringstream out;
  out << "cell,scene,size,strategy,variant,workload,threads,query";
  for (const auto& c : counter_names()) out << "," << c;
  out << "\n";
  for (const auto& r : records) {
    if (!r.contains("counters_by_query")) continue;
    const QueryCounters split = r["counters_by_query"].get<QueryCounters>();
    for (std::size_t q = 0; q < kQueryTypeCount; ++q) {
      const Counters& c = split.by_type[q];
      if (c == Counters{}) continue;
      out << str(r, "cell") << "," << str(r, "scene") << "," << num(r, "size") << ","
          << str(r, "strategy") << "," << str(r, "variant") << "," << str(r, "workload") << ","
          << num(r, "threads") << "," << query_type_name(QueryType(q));
      for (std::size_t i = 0; i < kCounterCount; ++i) out << "," << c.value[i];
      out << "\n";
    }
  }
  return out.str();
}

nlohmann::json results_benchmark_json(const Experiment& e, const std::vector<nlohmann::json>& records,
                                      const nlohmann::json& extra_context) {
  nlohmann::json benchmarks = nlohmann::json::array();
  for (const auto& r : records) {
    if (r.value("status", "") != "ok") {
      benchmarks.push_back({{"name", r["cell"]}, {"run_name", r["cell"]}, {"run_type", "iteration"},
                            {"error_occurred", true}, {"error_message", r.value("reason", "")}});
      continue;
    }
    for (nlohmann::json run : r.value("gbench", nlohmann::json::array())) {
      for (const char* k : {"speedup_brute", "speedup_baseline", "mrays_per_s", "count_overhead"})
        if (r.contains(k)) run[k] = r[k];
      benchmarks.push_back(std::move(run));
    }
  }
  nlohmann::json context = run_context(e);
  if (extra_context.is_object()) context.update(extra_context);
  return {{"context", context}, {"benchmarks", benchmarks}};
}

void write_results(const std::filesystem::path& dir, const Experiment& e,
                   std::vector<nlohmann::json> records, const nlohmann::json& extra_context) {
  add_derived_figures(e, records);
  write_file_atomically(dir / (e.name + ".csv"), results_csv(records));
  const bool renders = std::any_of(records.begin(), records.end(), [](const nlohmann::json& r) {
    return r.contains("counters_by_query");
  });
  if (renders) write_file_atomically(dir / (e.name + ".by_query.csv"), results_by_query_csv(records));
  write_file_atomically(dir / (e.name + ".json"), results_benchmark_json(e, records, extra_context).dump(2) + "\n");
}

}  // namespace cb
