// The sweep runner: budget skips are recorded, --filter selects cells, and a sweep killed with
// SIGKILL mid-run and restarted with --resume ends with the same files (apart from timings) as
// an uninterrupted one — run on the real `cullbench` binary.
#include "harness/sweep.hpp"

#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <fcntl.h>
#include <unistd.h>

#include <chrono>
#include <fstream>
#include <set>
#include <sstream>
#include <thread>

#include "harness_fixtures.hpp"
#include "run_cli.hpp"
#include "io/atomic_write.hpp"
#include "io/scene_io.hpp"

namespace cb {
namespace {

std::size_t line_count(const std::filesystem::path& p) {
  std::ifstream in(p);
  return std::size_t(std::count(std::istreambuf_iterator<char>(in), {}, '\n'));
}

// A build that stops at a resource cap (here the octree's node cap, set tiny) is recorded
// for every workload of that variant, and the rest of the sweep still runs.
TEST(Sweep, ABuildStoppedAtACapIsRecordedAndTheSweepGoesOn) {
  test::TempDir dir;
  nlohmann::json doc = test::tiny_experiment({400}, 16);
  doc["strategies"] = {{{"name", "octree"}, {"params", {{"max_nodes", {9, 16777216}}, {"leaf_size", 1}}}},
                       {{"name", "bvh"}}};
  doc["mode"] = "count";
  const Experiment e = test::experiment_from(doc);
  const SweepSummary s = run_sweep(e, {dir.path, "", false});
  EXPECT_EQ(s.selected, 6u);
  EXPECT_EQ(s.skipped, 2u);  // octree max_nodes=9: eye and shadow
  EXPECT_EQ(s.ran, 4u);
  const auto rows = test::read_csv(s.csv);
  const auto& head = rows[0];
  const auto col = [&](const std::string& n) { return std::size_t(std::find(head.begin(), head.end(), n) - head.begin()); };
  for (std::size_t i = 1; i < rows.size(); ++i) {
    if (rows[i][col("status")] != "skipped") continue;
    EXPECT_EQ(rows[i][col("strategy")], "octree");
    EXPECT_NE(rows[i][col("reason")].find("max_nodes=9"), std::string::npos) << rows[i][col("reason")];
  }
}

TEST(Sweep, BudgetSkipsAreRecordedWithAReason) {
  test::TempDir dir;
  nlohmann::json doc = test::tiny_experiment({50, 400}, 16);
  doc["budget"] = {{"max_prim_tests", 256.0 * 100}};  // brute on 50 fits, on 400 does not
  doc["mode"] = "count";
  const Experiment e = test::experiment_from(doc);
  const SweepSummary s = run_sweep(e, {dir.path, "", false});
  EXPECT_EQ(s.selected, 12u);
  EXPECT_GE(s.skipped, 1u);  // uniform-400 brute eye (256 × 400 > budget); shadow if it has enough rays
  const auto rows = test::read_csv(s.csv);
  const auto& head = rows[0];
  const auto col = [&](const std::string& n) { return std::size_t(std::find(head.begin(), head.end(), n) - head.begin()); };
  std::size_t skipped = 0;
  for (std::size_t i = 1; i < rows.size(); ++i) {
    if (rows[i][col("status")] != "skipped") continue;
    ++skipped;
    EXPECT_EQ(rows[i][col("strategy")], "brute");
    EXPECT_EQ(rows[i][col("scene")], "uniform-400");
    EXPECT_NE(rows[i][col("reason")].find("over budget"), std::string::npos);
  }
  EXPECT_EQ(skipped, s.skipped);
  const nlohmann::json gb = nlohmann::json::parse(read_text_file(s.json));
  std::size_t errors = 0;
  for (const auto& b : gb["benchmarks"]) errors += b.value("error_occurred", false);
  EXPECT_EQ(errors, s.skipped);
  EXPECT_EQ(gb["context"]["experiment_hash"], e.hash);
}

TEST(Sweep, FilterRunsOnlyMatchingCells) {
  test::TempDir dir;
  nlohmann::json doc = test::tiny_experiment({50}, 8);
  doc["mode"] = "count";
  const SweepSummary s = run_sweep(test::experiment_from(doc), {dir.path, "leaf_size=4/eye", false});
  EXPECT_EQ(s.selected, 1u);
  EXPECT_EQ(s.ran, 1u);
  const auto rows = test::read_csv(s.csv);
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows[1][0], "uniform-50/bvh:leaf_size=4/eye-8x8/t1");
}

// An exact strategy whose hits differ from the reference's is a defect (in it or in the
// reference): the sweep still writes every result, then `cullbench sweep` exits 1 naming the
// cell. A mismatch kept in the journal fails a resumed sweep too; here one is planted there.
TEST(Sweep, AnExactStrategyThatDisagreesWithTheReferenceFailsTheSweep) {
  test::TempDir dir;
  nlohmann::json doc = test::tiny_experiment({50}, 8);
  doc["mode"] = "count";
  const std::filesystem::path experiment = dir.path / "disagree.json";
  write_file_atomically(experiment, doc.dump());
  const std::filesystem::path out = dir.path / "out";
  const test::CliResult clean = test::run_cli("sweep " + experiment.string() + " --out " + out.string());
  ASSERT_EQ(clean.exit_code, 0) << clean.err;

  const std::filesystem::path journal = out / "journal.jsonl";
  std::istringstream lines(read_text_file(journal));
  std::string line, planted, cell;
  for (bool header = true; std::getline(lines, line); header = false) {
    nlohmann::json r = nlohmann::json::parse(line);
    if (!header && cell.empty() && r.value("strategy", "") == "brute") {
      cell = r["cell"];
      r["mismatches"] = 2;
    }
    planted += r.dump() + "\n";
  }
  ASSERT_FALSE(cell.empty());
  write_file_atomically(journal, planted);

  const test::CliResult resumed = test::run_cli("sweep " + experiment.string() + " --out " + out.string() + " --resume");
  EXPECT_EQ(resumed.exit_code, 1);
  EXPECT_NE(resumed.err.find("error: 1 cells of exact strategies"), std::string::npos) << resumed.err;
  EXPECT_NE(resumed.err.find(cell), std::string::npos) << resumed.err;
  EXPECT_TRUE(std::filesystem::exists(out / "disagree.csv"));  // results first, then the failure
}

pid_t spawn_sweep(const std::filesystem::path& experiment, const std::filesystem::path& out, bool resume) {
  const pid_t pid = fork();
  if (pid == 0) {
    const int devnull = ::open("/dev/null", O_WRONLY);
    dup2(devnull, 1);
    dup2(devnull, 2);
    std::vector<std::string> args = {CB_CLI_PATH, "sweep", experiment.string(), "--out", out.string()};
    if (resume) args.push_back("--resume");
    std::vector<char*> argv;
    for (auto& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    execv(argv[0], argv.data());
    _exit(127);
  }
  return pid;
}

int wait_exit(pid_t pid) {
  int status = 0;
  waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

TEST(Sweep, KilledSweepResumesWithoutLoss) {
  test::TempDir dir;
  nlohmann::json doc = test::tiny_experiment({500, 2000, 4000}, 32);
  doc["name"] = "resume";
  doc["strategies"].push_back({{"name", "bvh-sphere"}});
  doc["min_time"] = 0.005;
  const std::filesystem::path experiment = dir.path / "resume.json";
  {
    std::ofstream(experiment) << doc.dump(1);
  }
  const std::size_t cells = 3 * 4 * 2;

  const auto whole = dir.path / "whole", killed = dir.path / "killed";
  ASSERT_EQ(wait_exit(spawn_sweep(experiment, whole, false)), 0);

  const pid_t pid = spawn_sweep(experiment, killed, false);
  const auto journal = killed / "journal.jsonl";
  // Kill once a third of the cells are journaled: mid-run, with finished cells to keep.
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (std::chrono::steady_clock::now() < deadline &&
         (!std::filesystem::exists(journal) || line_count(journal) < 1 + cells / 3))
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  ASSERT_EQ(kill(pid, SIGKILL), 0);
  int status = 0;
  waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFSIGNALED(status)) << "the sweep finished before it could be killed";
  const std::size_t kept = line_count(journal) - 1;
  ASSERT_LT(kept, cells);
  EXPECT_FALSE(std::filesystem::exists(killed / "resume.csv"));

  ASSERT_EQ(wait_exit(spawn_sweep(experiment, killed, true)), 0);
  // Every cell once in the journal: finished cells were kept, not redone.
  EXPECT_EQ(line_count(journal), cells + 1);
  std::set<std::string> names;
  std::istringstream lines(read_text_file(journal));
  std::string line;
  std::getline(lines, line);  // header
  while (std::getline(lines, line)) names.insert(nlohmann::json::parse(line)["cell"].get<std::string>());
  EXPECT_EQ(names.size(), cells);

  EXPECT_EQ(test::without_timing_columns(test::read_csv(killed / "resume.csv")),
            test::without_timing_columns(test::read_csv(whole / "resume.csv")));
  EXPECT_EQ(test::benchmark_entries_without_timings(killed / "resume.json"),
            test::benchmark_entries_without_timings(whole / "resume.json"));
}

TEST(Sweep, ResumeRefusesAChangedExperiment) {
  test::TempDir dir;
  nlohmann::json doc = test::tiny_experiment({50}, 8);
  doc["mode"] = "count";
  Experiment e = test::experiment_from(doc);
  e.hash = "1111";
  run_sweep(e, {dir.path, "", false});
  e.hash = "2222";
  EXPECT_THROW(run_sweep(e, {dir.path, "", true}), UsageError);
}

}  // namespace
}  // namespace cb
