// An experiment split into shards: one scene instance and one thread count each, with every
// strategy, variant and workload of them, so that the interleaved timing rounds, and every
// ratio taken from them, stay inside one job on one node. Each shard's output folder records
// the hashes of the experiment file and of the binary that ran it, the CPU model and the shard
// id; a merge of every shard's output writes the files a one-machine sweep writes.
#pragma once

#include <filesystem>
#include <ostream>
#include <string>
#include <vector>

#include "harness/cells.hpp"
#include "harness/sweep.hpp"

namespace cb {

struct Shard {
  std::string id;  // "<scene instance>.t<threads>", e.g. "balls-2.t1"
  int threads = 1;
  std::vector<Cell> cells;  // in cell order
};

// The shards in cell order (scene-major, then thread count).
std::vector<Shard> plan_shards(const Experiment& e);

// `--plan`: one line per shard, "ID THREADS CELLS", separated by spaces.
void print_plan(const Experiment& e, std::ostream& out);

// Runs shard `id` into `out`, which must not exist or be empty: the shard is written into
// "<out>.partial" (removed first, if a killed run left one) and renamed to `out` when complete.
// UsageError for an id the plan lacks.
SweepSummary run_shard(const Experiment& e, const std::string& id, const std::filesystem::path& out);

// Merges the outputs of every shard of one experiment into `out` (journal, JSON and CSV as
// `run_sweep` writes them, plus the shards' hosts and CPU models in the JSON's context).
// InputError naming the folder for a shard of another experiment file or binary, an id the
// plan lacks, a shard given twice or missing.
SweepSummary merge_shards(const std::vector<std::filesystem::path>& shard_dirs, const std::filesystem::path& out,
                          const Experiment& e);

// The experiment file a shard's output folder records (absolute). InputError when `dir` is not one.
std::filesystem::path shard_experiment_file(const std::filesystem::path& dir);

}  // namespace cb
