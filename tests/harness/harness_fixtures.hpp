// Small experiments for the harness tests (header-only: the test folder builds only its
// *_test.cpp files): a parsed experiment from inline JSON, and a temporary folder.
#pragma once

#include <algorithm>
#include <filesystem>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include <unistd.h>

#include "core/error.hpp"
#include "harness/experiment.hpp"
#include "io/scene_io.hpp"

namespace cb::test {

// Parses `doc` as if it were the file "quick.json" in the source tree's experiments/ folder,
// written on one line (so every error names line 1).
Experiment experiment_from(const nlohmann::json& doc);

// The message of the InputError that parsing `doc` throws ("" when it does not throw).
std::string experiment_error(const nlohmann::json& doc);

// A tiny valid experiment: uniform scenes of `sizes`, brute + bvh, eye + shadow at `res`².
nlohmann::json tiny_experiment(std::vector<int> sizes = {50, 200}, int res = 16);


struct TempDir {
  std::filesystem::path path;
  TempDir();
  ~TempDir();
};

inline Experiment experiment_from(const nlohmann::json& doc) {
  return parse_experiment(doc.dump(), "quick.json", std::filesystem::path(CB_SOURCE_DIR) / "experiments", CB_SOURCE_DIR);
}

inline std::string experiment_error(const nlohmann::json& doc) {
  try {
    experiment_from(doc);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

inline nlohmann::json tiny_experiment(std::vector<int> sizes, int res) {
  return {{"scenes", {{{"generator", "uniform"}, {"sizes", sizes}}}},
          {"strategies", {{{"name", "brute"}}, {{"name", "bvh"}, {"params", {{"leaf_size", {1, 4}}}}}}},
          {"workloads", {{{"type", "eye"}, {"resolution", {res, res}}}, {{"type", "shadow"}, {"resolution", {res, res}}}}},
          {"repetitions", 2},
          {"min_time", 0.001}};
}

inline TempDir::TempDir() {
  std::string tmpl = (std::filesystem::temp_directory_path() / "cb_harness_XXXXXX").string();
  path = mkdtemp(tmpl.data());
}

inline TempDir::~TempDir() {
  std::error_code ec;
  std::filesystem::remove_all(path, ec);
}

// A results CSV as rows of fields (quoted fields unquoted).
inline std::vector<std::vector<std::string>> read_csv(const std::filesystem::path& p) {
  std::vector<std::vector<std::string>> rows;
  std::istringstream in(read_text_file(p));
  std::string line;
  while (std::getline(in, line)) {
    std::vector<std::string> row;
    std::string field;
    bool quoted = false;
    for (char c : line) {
      if (c == '"') quoted = !quoted;
      else if (c == ',' && !quoted) row.push_back(std::exchange(field, {}));
      else field += c;
    }
    row.push_back(field);
    rows.push_back(row);
  }
  return rows;
}

// Columns that legitimately differ between two runs of the same cells.
inline const std::set<std::string> kTimingColumns = {"build_ms", "time_ms", "time_ms_min", "time_ms_max", "time_ms_stddev",
                                              "mrays_per_s", "speedup_brute", "speedup_baseline", "count_ms",
                                              "count_overhead"};

inline std::vector<std::vector<std::string>> without_timing_columns(std::vector<std::vector<std::string>> rows) {
  std::vector<std::size_t> drop;
  for (std::size_t i = 0; i < rows[0].size(); ++i)
    if (kTimingColumns.count(rows[0][i])) drop.push_back(i);
  for (auto& r : rows)
    for (auto it = drop.rbegin(); it != drop.rend(); ++it) r.erase(r.begin() + long(*it));
  return rows;
}

inline nlohmann::json benchmark_entries_without_timings(const std::filesystem::path& p) {
  nlohmann::json gb = nlohmann::json::parse(read_text_file(p))["benchmarks"];
  // start_s is when a repetition ran; family_index is the cell's place in its timing round,
  // which a resume changes (only the unfinished cells of a group are timed together).
  for (auto& b : gb)
    for (const char* k : {"real_time", "cpu_time", "iterations", "items_per_second", "build_ms", "count_overhead",
                          "mrays_per_s", "speedup_brute", "speedup_baseline", "start_s", "family_index"})
      b.erase(k);
  return gb;
}

}  // namespace cb::test
