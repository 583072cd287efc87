// `cullbench sweep --plan / --shard / --merge` end to end on the real binary: the plan's ids
// run one by one and merge (without naming the experiment again) into the whole sweep's
// files (tests/harness/shards_test.cpp checks their counts); a shard id the plan lacks, a missing shard and a shard of another experiment file
// are each one line on stderr and a non-zero exit.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "run_cli.hpp"

namespace cb::test {
namespace {

struct Folder {
  std::filesystem::path path;
  Folder() {
    std::string tmpl = (std::filesystem::temp_directory_path() / "cb_cli_sweep_XXXXXX").string();
    path = mkdtemp(tmpl.data());
  }
  ~Folder() {
    std::error_code ec;
    std::filesystem::remove_all(path, ec);
  }
};

std::string experiment(const std::filesystem::path& dir, const std::string& name, const std::string& description) {
  const nlohmann::json doc = {{"name", name}, {"description", description},
                              {"scenes", {{{"generator", "uniform"}, {"sizes", {30, 60}}}}},
                              {"strategies", {{{"name", "brute"}}, {{"name", "bvh"}}}},
                              {"workloads", {{{"type", "eye"}, {"resolution", {8, 8}}}}},
                              {"mode", "count"}};
  const auto path = dir / (name + ".json");
  std::ofstream(path) << doc.dump(1);
  return path.string();
}

std::size_t lines(const std::string& s) { return std::size_t(std::count(s.begin(), s.end(), '\n')); }

TEST(CliSweep, ShardsRunByIdAndMergeIntoTheWholeSweep) {
  Folder dir;
  const std::string exp = experiment(dir.path, "two", "two shards");
  const CliResult plan = run_cli("sweep " + exp + " --plan");
  ASSERT_EQ(plan.exit_code, 0) << plan.err;
  EXPECT_EQ(plan.out, "uniform-30.t1 1 2\nuniform-60.t1 1 2\n");
  const std::string a = (dir.path / "a").string(), b = (dir.path / "b").string();
  ASSERT_EQ(run_cli("sweep " + exp + " --shard uniform-30.t1 --out " + a).exit_code, 0);
  ASSERT_EQ(run_cli("sweep " + exp + " --shard uniform-60.t1 --out " + b).exit_code, 0);

  const CliResult again = run_cli("sweep " + exp + " --shard uniform-60.t1 --out " + b);
  EXPECT_EQ(again.exit_code, 2);
  EXPECT_NE(again.err.find("exists and is not empty"), std::string::npos) << again.err;

  const std::string merged = (dir.path / "merged").string();
  const CliResult merge = run_cli("sweep --merge " + b + " " + a + " --out " + merged);
  ASSERT_EQ(merge.exit_code, 0) << merge.err;
  for (const char* file : {"two.csv", "two.json", "journal.jsonl"})
    EXPECT_TRUE(std::filesystem::exists(std::filesystem::path(merged) / file)) << file;
  EXPECT_NE(merge.out.find("two: 4 cells"), std::string::npos) << merge.out;
}

TEST(CliSweep, BadShardInputIsOneLineAndANonZeroExit) {
  Folder dir;
  const std::string exp = experiment(dir.path, "two", "two shards");
  const std::string other = experiment(dir.path, "other", "the same cells, another file");
  const CliResult unknown = run_cli("sweep " + exp + " --shard uniform-90.t1 --out " + (dir.path / "x").string());
  EXPECT_EQ(unknown.exit_code, 2);
  EXPECT_EQ(lines(unknown.err), 1u) << unknown.err;
  EXPECT_NE(unknown.err.find("--shard 'uniform-90.t1'"), std::string::npos) << unknown.err;

  const CliResult filtered = run_cli("sweep " + exp + " --plan --filter bvh");
  EXPECT_EQ(filtered.exit_code, 2);
  EXPECT_NE(filtered.err.find("take neither --filter nor --resume"), std::string::npos) << filtered.err;

  const std::string a = (dir.path / "a").string(), o = (dir.path / "o").string();
  ASSERT_EQ(run_cli("sweep " + exp + " --shard uniform-30.t1 --out " + a).exit_code, 0);
  ASSERT_EQ(run_cli("sweep " + other + " --shard uniform-60.t1 --out " + o).exit_code, 0);
  const CliResult missing = run_cli("sweep " + exp + " --merge " + a + " --out " + (dir.path / "m").string());
  EXPECT_EQ(missing.exit_code, 1);
  EXPECT_EQ(lines(missing.err), 1u) << missing.err;
  EXPECT_NE(missing.err.find("shard 'uniform-60.t1'"), std::string::npos) << missing.err;
  EXPECT_NE(missing.err.find("is missing"), std::string::npos) << missing.err;

  const CliResult mixed = run_cli("sweep --merge " + a + " " + o + " --out " + (dir.path / "m").string());
  EXPECT_EQ(mixed.exit_code, 1);
  EXPECT_EQ(lines(mixed.err), 1u) << mixed.err;
  EXPECT_NE(mixed.err.find(o + "/shard.json: a shard of another experiment file"), std::string::npos) << mixed.err;
  EXPECT_FALSE(std::filesystem::exists(dir.path / "m" / "two.csv"));
}

}  // namespace
}  // namespace cb::test
