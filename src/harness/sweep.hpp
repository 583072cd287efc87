// `cullbench sweep`: runs an experiment's cells, each registered at run time as a Google
// Benchmark (timing pass: non-counting batch calls, median of the repetitions) plus one
// counting pass, journals each finished cell (see journal.hpp), and writes the results files.
#pragma once

#include <filesystem>
#include <ostream>
#include <string>

#include "harness/experiment.hpp"

namespace cb {

struct SweepOptions {
  std::filesystem::path out_dir;  // "" = results/<experiment name>
  std::string filter;             // regex over cell names; "" = all
  bool resume = false;
};

struct SweepSummary {
  std::size_t selected = 0, ran = 0, resumed = 0, skipped = 0;
  std::size_t mismatching = 0;  // cells whose hits differ from the reference strategy's
  std::filesystem::path json, csv;
};

SweepSummary run_sweep(const Experiment& e, const SweepOptions& options);

// `--list`: one line per selected cell, then a count.
void list_cells(const Experiment& e, const std::string& filter, std::ostream& out);

}  // namespace cb
