// `cullbench check [GOLDEN_DIR] [--bless]`: recomputes the golden counts and prints every
// counter that moved; exit 1 on any change. --bless rewrites them (exit 0).
#include <iostream>
#include <memory>

#include "commands.hpp"
#include "harness/golden.hpp"

namespace cb {

CommandRunner setup_check(CLI::App& sub) {
  struct Args {
    std::string dir = std::string(CB_SOURCE_DIR) + "/results/golden";
    bool bless = false;
  };
  auto a = std::make_shared<Args>();
  sub.add_option("golden_dir", a->dir, "folder with definition.json and counts.json")
      ->capture_default_str();
  sub.add_flag("--bless", a->bless, "rewrite counts.json with the recomputed counts");
  return [a] { return run_golden_check(a->dir, a->bless, std::cout); };
}

}  // namespace cb
