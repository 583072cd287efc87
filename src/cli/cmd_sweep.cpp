// `cullbench sweep EXPERIMENT [--out DIR] [--filter REGEX] [--resume] [--list]`: runs an
// experiment file (see docs/experiment-format.md) and writes results/<name>/<name>.{json,csv}.
// `--plan` lists its shards, `--shard ID --out DIR` runs one, and `--merge DIR... --out DIR`
// merges their outputs into the files a whole sweep writes (docs/cluster.md).
#include <iostream>
#include <memory>

#include "commands.hpp"
#include "core/error.hpp"
#include "harness/shards.hpp"
#include "harness/sweep.hpp"

namespace cb {
namespace {

// Prints the summary and returns the exit code: 1 when an exact strategy disagreed with the
// reference (after the results are written).
int report(const Experiment& e, const SweepSummary& s) {
  std::cout << e.name << ": " << s.selected << " cells: " << s.ran << " run, " << s.resumed
            << " kept from the journal, " << s.skipped << " skipped\n"
            << "results: " << s.json.string() << ", " << s.csv.string() << "\n";
  if (s.inexact_mismatching > 0)
    std::cout << "note: " << s.inexact_mismatching << " cells of inexact strategies returned hits that "
              << "differ from the reference strategy '" << e.reference << "' (column mismatches)\n";
  if (s.exact_mismatching_cells.empty()) return 0;
  // An exact strategy disagreeing is a defect in it or in the reference: fail, naming the
  // first cell (its record has "first_mismatch").
  std::cerr << "error: " << s.exact_mismatching_cells.size() << " cells of exact strategies returned hits that differ "
            << "from the reference strategy '" << e.reference << "', first "
            << s.exact_mismatching_cells.front() << " (see first_mismatch in " << s.json.string() << ")\n";
  return 1;
}

}  // namespace

CommandRunner setup_sweep(CLI::App& sub) {
  struct Args {
    std::string experiment, out, filter, shard;
    std::vector<std::string> merge;
    bool resume = false, list = false, plan = false;
  };
  auto a = std::make_shared<Args>();
  sub.add_option("experiment", a->experiment, "experiment file (experiments/*.json); with --merge, "
                                              "default the file the shards recorded");
  sub.add_option("--out", a->out, "output folder (default results/<experiment name>)");
  sub.add_option("--filter", a->filter, "only cells whose name matches this regex");
  sub.add_flag("--resume", a->resume, "keep the cells already in the output folder's journal");
  sub.add_flag("--list", a->list, "validate and list the cells, run nothing");
  sub.add_flag("--plan", a->plan, "list the shards, one line each: ID THREADS CELLS");
  sub.add_option("--shard", a->shard, "run one shard (an ID of --plan) into --out");
  sub.add_option("--merge", a->merge, "merge these shard output folders into --out")->expected(1, -1);
  return [a] {
    const int modes = int(a->list) + int(a->plan) + int(!a->shard.empty()) + int(!a->merge.empty());
    if (modes > 1) throw UsageError("--list, --plan, --shard and --merge exclude each other");
    if ((a->plan || !a->shard.empty() || !a->merge.empty()) && (!a->filter.empty() || a->resume))
      throw UsageError("--plan, --shard and --merge take neither --filter nor --resume");
    if ((!a->shard.empty() || !a->merge.empty()) && a->out.empty())
      throw UsageError((a->shard.empty() ? "--merge" : "--shard") + std::string(" needs --out DIR"));
    if (a->experiment.empty() && a->merge.empty()) throw UsageError("experiment file required");
    if (!a->merge.empty()) {
      const std::vector<std::filesystem::path> dirs(a->merge.begin(), a->merge.end());
      const Experiment e = load_experiment(a->experiment.empty() ? shard_experiment_file(dirs.front())
                                                                  : std::filesystem::path(a->experiment));
      return report(e, merge_shards(dirs, a->out, e));
    }
    const Experiment e = load_experiment(a->experiment);
    if (a->list) {
      list_cells(e, a->filter, std::cout);
      return 0;
    }
    if (a->plan) {
      print_plan(e, std::cout);
      return 0;
    }
    if (!a->shard.empty()) return report(e, run_shard(e, a->shard, a->out));
    return report(e, run_sweep(e, {a->out, a->filter, a->resume}));
  };
}

}  // namespace cb
