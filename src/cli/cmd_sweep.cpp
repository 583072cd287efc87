// `cullbench sweep EXPERIMENT [--out DIR] [--filter REGEX] [--resume] [--list]`: runs an
// experiment file (see docs/experiment-format.md) and writes results/<name>/<name>.{json,csv}.
#include <iostream>
#include <memory>

#include "commands.hpp"
#include "harness/sweep.hpp"

namespace cb {

CommandRunner setup_sweep(CLI::App& sub) {
  struct Args {
    std::string experiment, out, filter;
    bool resume = false, list = false;
  };
  auto a = std::make_shared<Args>();
  sub.add_option("experiment", a->experiment, "experiment file (experiments/*.json)")->required();
  sub.add_option("--out", a->out, "output folder (default results/<experiment name>)");
  sub.add_option("--filter", a->filter, "only cells whose name matches this regex");
  sub.add_flag("--resume", a->resume, "keep the cells already in the output folder's journal");
  sub.add_flag("--list", a->list, "validate and list the cells, run nothing");
  return [a] {
    const Experiment e = load_experiment(a->experiment);
    if (a->list) {
      list_cells(e, a->filter, std::cout);
      return 0;
    }
    const SweepSummary s = run_sweep(e, {a->out, a->filter, a->resume});
    std::cout << e.name << ": " << s.selected << " cells: " << s.ran << " run, " << s.resumed
              << " kept from the journal, " << s.skipped << " skipped\n"
              << "results: " << s.json.string() << ", " << s.csv.string() << "\n";
    if (s.inexact_mismatching > 0)
      std::cout << "note: " << s.inexact_mismatching << " cells of inexact strategies returned hits that "
                << "differ from the reference strategy '" << e.reference << "' (column mismatches)\n";
    if (s.exact_mismatching_cells.empty()) return 0;
    // An exact strategy disagreeing is a defect in it or in the reference: fail, after the
    // results are written, naming the first cell (its record has "first_mismatch").
    std::cerr << "error: " << s.exact_mismatching_cells.size() << " cells of exact strategies returned hits that differ "
              << "from the reference strategy '" << e.reference << "', first "
              << s.exact_mismatching_cells.front() << " (see first_mismatch in " << s.json.string() << ")\n";
    return 1;
  };
}

}  // namespace cb
