// The journal: records survive a reopen with --resume, a torn last line (a kill mid-write) is
// dropped and overwritten, and a fresh start forgets everything.
#include "harness/journal.hpp"

#include <gtest/gtest.h>

#include <fstream>

#include "harness_fixtures.hpp"
#include "io/scene_io.hpp"

namespace cb {
namespace {

TEST(Journal, ResumeKeepsRecordsAndDropsATornLine) {
  test::TempDir dir;
  Experiment e = test::experiment_from(test::tiny_experiment());
  e.hash = "abc";
  const auto path = dir.path / "journal.jsonl";
  {
    Journal j(path, e, false);
    j.append({{"cell", "a"}, {"v", 1}});
    j.append({{"cell", "b"}, {"v", 2}});
  }
  std::ofstream(path, std::ios::app) << R"({"cell": "c", "v")";  // killed mid-write
  {
    Journal j(path, e, true);
    ASSERT_EQ(j.finished().size(), 2u);
    EXPECT_EQ(j.finished().at("b")["v"], 2);
    j.append({{"cell", "c"}, {"v", 3}});
  }
  const std::string text = read_text_file(path);
  EXPECT_EQ(std::count(text.begin(), text.end(), '\n'), 4);  // header + a, b, c
  EXPECT_EQ(text.find("\"v\"}"), std::string::npos);
  Journal again(path, e, true);
  EXPECT_EQ(again.finished().size(), 3u);
  Journal fresh(path, e, false);
  EXPECT_TRUE(fresh.finished().empty());
}

}  // namespace
}  // namespace cb
