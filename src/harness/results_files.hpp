// The sweep's final files under results/<experiment>/: Google Benchmark's JSON format
// (context extended by run_context, one entry per run, counters per ray as user counters) and a
// flat CSV with one row per cell; sweeps with render workloads add <name>.by_query.csv, the
// long format of their counters per query type (one row per cell and query type that ran).
// All are rebuilt from the journal's records in cell order, so a resumed sweep writes the same
// files as an uninterrupted one apart from timings.
#pragma once

#include <filesystem>
#include <vector>

#include <nlohmann/json.hpp>

#include "harness/experiment.hpp"

namespace cb {

// Adds the cross-cell figures (speed-up over brute and over the baseline in the same run,
// Mrays/s, counting overhead) to each record; records are in cell order.
void add_derived_figures(const Experiment& e, std::vector<nlohmann::json>& records);

std::string results_csv(const std::vector<nlohmann::json>& records);
std::string results_by_query_csv(const std::vector<nlohmann::json>& records);
nlohmann::json results_benchmark_json(const Experiment& e, const std::vector<nlohmann::json>& records,
                                      const nlohmann::json& extra_context = {});

// Writes <dir>/<name>.json, <dir>/<name>.csv and (render workloads) <dir>/<name>.by_query.csv
// atomically; `extra_context` (an object, or null) is merged into the JSON's context.
void write_results(const std::filesystem::path& dir, const Experiment& e,
                   std::vector<nlohmann::json> records, const nlohmann::json& extra_context = {});

}  // namespace cb
