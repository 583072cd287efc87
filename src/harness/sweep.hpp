// `cullbench sweep`: runs an experiment's cells, each registered at run time as a Google
// Benchmark (timing pass: non-counting batch calls, median of the repetitions; by default the
// cells that differ only in strategy/params are timed in interleaved rounds) plus one counting
// pass, journals each finished cell (see journal.hpp), and writes the results files.
#pragma once

#include <filesystem>
#include <map>
#include <ostream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "harness/cells.hpp"
#include "harness/experiment.hpp"

namespace cb {

struct SweepOptions {
  std::filesystem::path out_dir;  // "" = results/<experiment name>
  std::string filter;             // regex over cell names; "" = all
  bool resume = false;
};

struct SweepSummary {
  std::size_t selected = 0, ran = 0, resumed = 0, skipped = 0;
  // Cells whose hits (id or t) differ from the reference strategy's: for an exact strategy a
  // defect (in it or in the reference), for an inexact one (Embree) expected near edges.
  std::vector<std::string> exact_mismatching_cells;
  std::size_t inexact_mismatching = 0;
  std::filesystem::path json, csv;
};

SweepSummary run_sweep(const Experiment& e, const SweepOptions& options);
// The same over exactly `cells` (a shard's), whatever options.filter says.
SweepSummary run_sweep_cells(const Experiment& e, const std::vector<Cell>& cells, const SweepOptions& options);

// The end of a sweep: flags the cells whose hits differ from the reference's and writes the
// results files into `dir` from every record in `finished` (cell name -> record; it holds
// `selected`), in cell order; `extra_context` is merged into the JSON's context. A merge of shards ends the
// same way.
SweepSummary finish_sweep(const Experiment& e, const std::vector<Cell>& selected,
                          const std::map<std::string, nlohmann::json>& finished,
                          const std::filesystem::path& dir, const nlohmann::json& extra_context = {});

// `--list`: one line per selected cell, then a count.
void list_cells(const Experiment& e, const std::string& filter, std::ostream& out);

}  // namespace cb
