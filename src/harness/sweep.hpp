// `cullbench sweep`: runs an experiment's cells, each registered at run time as a Google
// Benchmark (timing pass: non-counting batch calls, median of the repetitions; by default the
// cells that differ only in strategy/params are timed in interleaved rounds) plus one counting
// pass, journals each finished cell (see journal.hpp), and writes the results files.
#pragma once

#include <filesystem>
#include <ostream>
#include <string>
#include <vector>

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

// `--list`: one line per selected cell, then a count.
void list_cells(const Experiment& e, const std::string& filter, std::ostream& out);

}  // namespace cb
