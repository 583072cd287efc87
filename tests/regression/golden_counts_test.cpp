// The committed golden counts (results/golden/) still hold: every strategy counts exactly what
// it counted when they were blessed. A failure prints the table of moved counters; if the
// change is intended, run `cullbench check --bless` and commit counts.json.
#include <gtest/gtest.h>

#include <sstream>

#include "harness/golden.hpp"

namespace cb {
namespace {

TEST(GoldenCounts, NoCounterMoved) {
  std::ostringstream out;
  const int rc = run_golden_check(std::filesystem::path(CB_SOURCE_DIR) / "results/golden", false, out);
  EXPECT_EQ(rc, 0) << out.str();
}

}  // namespace
}  // namespace cb
