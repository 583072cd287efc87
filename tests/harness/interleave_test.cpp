// Interleaved timing: the cells that differ only in strategy/params (one scene instance,
// workload and thread count) are timed in rounds, repetition k of each in turn; each cell still
// gets its own repetitions, its counts do not change, and a resumed sweep re-times only the
// cells the journal lacks.
#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <sstream>

#include "harness/scene_work.hpp"
#include "harness/sweep.hpp"
#include "harness_fixtures.hpp"
#include "io/atomic_write.hpp"
#include "io/scene_io.hpp"

namespace cb {
namespace {

constexpr int kRepetitions = 3;

// One scene, three strategy variants, two workloads: two groups of three cells.
nlohmann::json three_strategies() {
  nlohmann::json doc = test::tiny_experiment({200}, 8);
  doc["repetitions"] = kRepetitions;
  return doc;
}

// The journal's records (header dropped), in the order they were appended.
std::vector<nlohmann::json> journal_records(const std::filesystem::path& dir) {
  std::vector<nlohmann::json> out;
  std::istringstream in(read_text_file(dir / "journal.jsonl"));
  std::string line;
  for (bool header = true; std::getline(in, line); header = false)
    if (!header) out.push_back(nlohmann::json::parse(line));
  return out;
}

struct TimedRun {
  double start_s;
  std::string cell;
  int repetition;
};

// Per group (workload, threads): its cells' timed repetitions in the order they started.
std::map<std::string, std::vector<TimedRun>> runs_by_group(const std::vector<nlohmann::json>& records) {
  std::map<std::string, std::vector<TimedRun>> groups;
  for (const auto& r : records) {
    const std::string key = r["workload"].get<std::string>() + "/t" + std::to_string(r["threads"].get<int>());
    for (const auto& run : r["gbench"])
      groups[key].push_back({run["start_s"].get<double>(), r["cell"], run["repetition_index"].get<int>()});
  }
  for (auto& [key, runs] : groups)
    std::sort(runs.begin(), runs.end(), [](const TimedRun& a, const TimedRun& b) { return a.start_s < b.start_s; });
  return groups;
}

std::vector<int> repetition_order(const std::vector<TimedRun>& runs) {
  std::vector<int> out;
  for (const TimedRun& r : runs) out.push_back(r.repetition);
  return out;
}

TEST(Interleave, RoundsRunRepetitionKOfEveryCellAndCountsMatchCellByCell) {
  test::TempDir dir;
  nlohmann::json doc = three_strategies();
  const SweepSummary interleaved = run_sweep(test::experiment_from(doc), {dir.path / "on", "", false});
  doc["interleave"] = false;
  const SweepSummary by_cell = run_sweep(test::experiment_from(doc), {dir.path / "off", "", false});
  ASSERT_EQ(interleaved.ran, 6u);
  ASSERT_EQ(by_cell.ran, 6u);

  const auto on = journal_records(dir.path / "on"), off = journal_records(dir.path / "off");
  ASSERT_EQ(on.size(), 6u);
  ASSERT_EQ(off.size(), 6u);
  std::map<std::string, nlohmann::json> off_by_cell;
  for (const auto& r : off) off_by_cell[r["cell"]] = r;
  for (const auto& r : on) {
    SCOPED_TRACE(r["cell"].get<std::string>());
    ASSERT_EQ(r["gbench"].size(), std::size_t(kRepetitions));
    for (int k = 0; k < kRepetitions; ++k) {
      EXPECT_EQ(r["gbench"][k]["repetition_index"], k);
      EXPECT_EQ(r["gbench"][k]["repetitions"], kRepetitions);
      EXPECT_GE(r["gbench"][k]["iterations"].get<int64_t>(), 1);
    }
    EXPECT_EQ(r["time"]["repetitions"], kRepetitions);
    EXPECT_GT(r["time"]["median_ms"].get<double>(), 0.0);
    EXPECT_EQ(without_timings(r), without_timings(off_by_cell.at(r["cell"])));  // same counts, same hits
    EXPECT_EQ(off_by_cell.at(r["cell"])["gbench"].size(), std::size_t(kRepetitions));
  }

  const auto on_groups = runs_by_group(on), off_groups = runs_by_group(off);
  ASSERT_EQ(on_groups.size(), 2u);
  for (const auto& [key, runs] : on_groups) {
    SCOPED_TRACE(key);
    EXPECT_EQ(repetition_order(runs), (std::vector<int>{0, 0, 0, 1, 1, 1, 2, 2, 2}));
    for (std::size_t round = 0; round < 3; ++round) {  // each round holds every cell once
      std::vector<std::string> cells;
      for (std::size_t j = 0; j < 3; ++j) cells.push_back(runs[3 * round + j].cell);
      std::sort(cells.begin(), cells.end());
      EXPECT_EQ(std::unique(cells.begin(), cells.end()), cells.end());
    }
  }
  for (const auto& [key, runs] : off_groups) {  // cell by cell: all of one, then the next
    SCOPED_TRACE(key);
    EXPECT_EQ(repetition_order(runs), (std::vector<int>{0, 1, 2, 0, 1, 2, 0, 1, 2}));
  }
}

// A journal holding two of a group's three cells: the resumed sweep times only the third,
// keeps the others' records as they were, and interleaves what it re-times.
TEST(Interleave, ResumeRetimesOnlyTheUnfinishedCellsOfAGroup) {
  test::TempDir dir;
  const Experiment e = test::experiment_from(three_strategies());
  run_sweep(e, {dir.path, "", false});
  const auto first = journal_records(dir.path);
  ASSERT_EQ(first.size(), 6u);

  // Keep the header, the whole shadow group and one eye cell; drop two eye cells.
  std::istringstream in(read_text_file(dir.path / "journal.jsonl"));
  std::string header;
  std::getline(in, header);
  std::string kept = header + "\n";
  std::vector<std::string> dropped;
  std::map<std::string, nlohmann::json> kept_records;
  for (const auto& r : first) {
    const bool eye = r["workload"].get<std::string>().rfind("eye", 0) == 0;
    if (eye && r["strategy"] != "brute") {
      dropped.push_back(r["cell"]);
    } else {
      kept += r.dump() + "\n";
      kept_records[r["cell"]] = r;
    }
  }
  ASSERT_EQ(dropped.size(), 2u);
  write_file_atomically(dir.path / "journal.jsonl", kept);

  const SweepSummary s = run_sweep(e, {dir.path, "", true});
  EXPECT_EQ(s.resumed, 4u);
  EXPECT_EQ(s.ran, 2u);
  const auto after = journal_records(dir.path);
  ASSERT_EQ(after.size(), 6u);
  for (std::size_t i = 0; i < 4; ++i) EXPECT_EQ(after[i], kept_records.at(after[i]["cell"]));  // untouched
  std::vector<std::string> retimed = {after[4]["cell"], after[5]["cell"]};
  std::sort(retimed.begin(), retimed.end());
  std::sort(dropped.begin(), dropped.end());
  EXPECT_EQ(retimed, dropped);
  const auto groups = runs_by_group({after[4], after[5]});
  ASSERT_EQ(groups.size(), 1u);
  EXPECT_EQ(repetition_order(groups.begin()->second), (std::vector<int>{0, 0, 1, 1, 2, 2}));
  for (const auto& r : {after[4], after[5]}) EXPECT_EQ(r["gbench"].size(), std::size_t(kRepetitions));
}

// Skipped cells (over budget) are still recorded, and do not hold up their group's timing.
TEST(Interleave, SkippedCellsAreRecordedAndTheRestOfTheGroupIsTimed) {
  test::TempDir dir;
  nlohmann::json doc = three_strategies();
  doc["budget"] = {{"max_prim_tests", 64.0 * 100}};  // brute: 64 eye rays × 200 spheres is over
  const SweepSummary s = run_sweep(test::experiment_from(doc), {dir.path, "", false});
  EXPECT_GE(s.skipped, 1u);
  std::size_t skipped = 0;
  for (const auto& r : journal_records(dir.path)) {
    if (r["status"] == "skipped") {
      ++skipped;
      EXPECT_EQ(r["strategy"], "brute");
      EXPECT_FALSE(r.contains("gbench"));
    } else {
      EXPECT_EQ(r["gbench"].size(), std::size_t(kRepetitions)) << r["cell"];
    }
  }
  EXPECT_EQ(skipped, s.skipped);
  EXPECT_EQ(s.ran + s.skipped, 6u);
}

}  // namespace
}  // namespace cb
