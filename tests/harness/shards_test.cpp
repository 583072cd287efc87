// Shards: the plan splits an experiment by scene instance and thread count; every shard run
// on its own and merged gives the files of one whole sweep (counts bit for bit); a merge
// refuses shards of another experiment file or binary, an id the plan lacks, a shard given
// twice and a missing one.
#include "harness/shards.hpp"

#include <gtest/gtest.h>

#include "core/error.hpp"
#include "harness/journal.hpp"
#include "harness_fixtures.hpp"
#include "io/atomic_write.hpp"
#include "io/scene_io.hpp"

namespace cb {
namespace {

// Two scene instances x two thread counts: four shards of 2 strategies' 3 variants x 2 workloads.
Experiment two_by_two() {
  nlohmann::json doc = test::tiny_experiment({50, 200}, 8);
  doc["name"] = "sharded";
  doc["threads"] = {1, 2};
  doc["repetitions"] = 1;
  Experiment e = test::experiment_from(doc);
  e.file = "sharded.json";
  return e;
}

// Runs every shard of `e` into dir/<id>; returns the folders in plan order.
std::vector<std::filesystem::path> run_all_shards(const Experiment& e, const std::filesystem::path& dir) {
  std::vector<std::filesystem::path> out;
  for (const Shard& s : plan_shards(e)) {
    out.push_back(dir / s.id);
    run_shard(e, s.id, out.back());
  }
  return out;
}

std::string merge_error(const std::vector<std::filesystem::path>& dirs, const std::filesystem::path& out,
                        const Experiment& e) {
  try {
    merge_shards(dirs, out, e);
  } catch (const InputError& err) {
    return err.what();
  }
  return "";
}

TEST(Shards, OneShardPerSceneInstanceAndThreadCountWithEveryStrategyAndWorkload) {
  const std::vector<Shard> shards = plan_shards(two_by_two());
  ASSERT_EQ(shards.size(), 4u);
  EXPECT_EQ(shards[0].id, "uniform-50.t1");
  EXPECT_EQ(shards[1].id, "uniform-50.t2");
  EXPECT_EQ(shards[3].id, "uniform-200.t2");
  for (const Shard& s : shards) {
    EXPECT_EQ(s.cells.size(), 3u * 2u) << s.id;
    for (const Cell& c : s.cells) EXPECT_EQ(c.threads, s.threads) << c.name;
  }
  std::ostringstream plan;
  print_plan(two_by_two(), plan);
  EXPECT_EQ(plan.str().substr(0, plan.str().find('\n')), "uniform-50.t1 1 6");
}

TEST(Shards, MergedShardsHaveTheCountsOfOneWholeSweep) {
  test::TempDir dir;
  const Experiment e = two_by_two();
  run_sweep(e, {dir.path / "whole", "", false});
  const auto shards = run_all_shards(e, dir.path / "shards");
  for (const auto& s : shards) {
    EXPECT_TRUE(std::filesystem::exists(s / "shard.json")) << s;
    EXPECT_FALSE(std::filesystem::exists(s.string() + ".partial")) << s;
  }
  const nlohmann::json m = nlohmann::json::parse(read_text_file(shards[2] / "shard.json"));
  EXPECT_EQ(m["shard"], "uniform-200.t1");
  EXPECT_EQ(m["experiment_hash"], e.hash);
  EXPECT_FALSE(m["binary_hash"].get<std::string>().empty());
  EXPECT_FALSE(m["cpu_model"].get<std::string>().empty());

  std::vector<std::filesystem::path> shuffled = {shards[3], shards[0], shards[2], shards[1]};
  const SweepSummary s = merge_shards(shuffled, dir.path / "merged", e);
  EXPECT_EQ(s.selected, 24u);
  const auto merged = test::read_csv(dir.path / "merged" / "sharded.csv");
  const auto whole = test::read_csv(dir.path / "whole" / "sharded.csv");
  ASSERT_EQ(merged.size(), 25u);
  EXPECT_EQ(test::without_timing_columns(merged), test::without_timing_columns(whole));
  EXPECT_EQ(test::benchmark_entries_without_timings(dir.path / "merged" / "sharded.json"),
            test::benchmark_entries_without_timings(dir.path / "whole" / "sharded.json"));
  const nlohmann::json context = nlohmann::json::parse(read_text_file(dir.path / "merged" / "sharded.json"))["context"];
  EXPECT_EQ(context["shards"].size(), 4u);
  EXPECT_EQ(context["experiment_hash"], e.hash);
  EXPECT_EQ(read_journal(dir.path / "merged" / "journal.jsonl", e).finished.size(), 24u);
}

class ShardMerge : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new test::TempDir;
    nlohmann::json doc = test::tiny_experiment({50, 200}, 8);
    doc["mode"] = "count";
    e_ = new Experiment(test::experiment_from(doc));
    e_->file = "tiny.json";
    shards_ = run_all_shards(*e_, dir_->path);
  }
  static void TearDownTestSuite() {
    delete e_;
    delete dir_;
  }
  static test::TempDir* dir_;
  static Experiment* e_;
  static std::vector<std::filesystem::path> shards_;
};
test::TempDir* ShardMerge::dir_ = nullptr;
Experiment* ShardMerge::e_ = nullptr;
std::vector<std::filesystem::path> ShardMerge::shards_;

TEST_F(ShardMerge, RefusesAMissingShard) {
  const std::string err = merge_error({shards_[0]}, dir_->path / "out", *e_);
  EXPECT_NE(err.find("shard 'uniform-200.t1' of tiny.json is missing (1 of 2 given"), std::string::npos) << err;
}

TEST_F(ShardMerge, RefusesAShardGivenTwice) {
  const std::string err = merge_error({shards_[0], shards_[0], shards_[1]}, dir_->path / "out", *e_);
  EXPECT_NE(err.find("shard 'uniform-50.t1' is given twice"), std::string::npos) << err;
}

TEST_F(ShardMerge, RefusesShardsOfAnotherExperimentFile) {
  Experiment other = *e_;
  other.hash = "0123456789abcdef";
  const std::string err = merge_error(shards_, dir_->path / "out", other);
  EXPECT_NE(err.find("shard.json: a shard of another experiment file"), std::string::npos) << err;
  EXPECT_NE(err.find(e_->hash), std::string::npos) << err;
}

// A manifest edited to name another binary, or a shard the plan lacks, is refused by name.
TEST_F(ShardMerge, RefusesAShardOfAnotherBinaryOrNotInThePlan) {
  for (const auto& [key, value, message] : {std::tuple{"binary_hash", "feedfacefeedface", "made by another cullbench binary"},
                                           std::tuple{"shard", "uniform-999.t1", "shard 'uniform-999.t1' is not in the plan"}}) {
    const std::filesystem::path copy = dir_->path / (std::string("edited-") + key);
    std::filesystem::copy(shards_[1], copy, std::filesystem::copy_options::recursive);
    nlohmann::json m = nlohmann::json::parse(read_text_file(copy / "shard.json"));
    m[key] = value;
    write_file_atomically(copy / "shard.json", m.dump());
    const std::string err = merge_error({shards_[0], copy}, dir_->path / "out", *e_);
    EXPECT_NE(err.find(copy.string() + "/shard.json: "), std::string::npos) << err;
    EXPECT_NE(err.find(message), std::string::npos) << err;
  }
}

TEST_F(ShardMerge, RefusesAFolderThatIsNoShard) {
  const std::string err = merge_error({shards_[0], dir_->path}, dir_->path / "out", *e_);
  EXPECT_NE(err.find("no shard.json"), std::string::npos) << err;
}

TEST(Shards, AnIdThePlanLacksIsAUsageError) {
  test::TempDir dir;
  EXPECT_THROW(run_shard(two_by_two(), "uniform-50.t3", dir.path / "s"), UsageError);
  EXPECT_FALSE(std::filesystem::exists(dir.path / "s"));
}

}  // namespace
}  // namespace cb
