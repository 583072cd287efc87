// `cullbench radiosity` and `render --radiosity` end to end: a solution saved and rendered from,
// counters that show only the rays the second pass needs, and one-line errors with exit codes
// 1 (bad input) and 2 (bad usage) for scenes, files and flags they cannot serve.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include <nlohmann/json.hpp>

#include "run_cli.hpp"
#include "test_support.hpp"

namespace cb::test {
namespace {

std::string temp(const std::string& name) {
  return (std::filesystem::temp_directory_path() / ("cb_rad_" + name)).string();
}

nlohmann::json read_json(const std::string& path) {
  std::ifstream in(path);
  return nlohmann::json::parse(in);
}

const std::string& cornell() {
  static const std::string path = source_path("experiments/scenes/cornell.json").string();
  return path;
}

TEST(CliRadiosity, SolvesSavesAndRendersAViewFromTheSolution) {
  const std::string solution = temp("cornell.json"), stats = temp("cornell.stats.json");
  const CliResult solve = run_cli("radiosity " + cornell() + " --patches 150 --rays 4 --threads 2 -o " +
                                  solution + " --stats " + stats);
  ASSERT_EQ(solve.exit_code, 0) << solve.err;
  EXPECT_NE(solve.out.find("gauss-seidel"), std::string::npos) << solve.out;
  const auto s = read_json(stats);
  EXPECT_GT(s["counters"]["rays"]["formfactor"].get<uint64_t>(), 0u);
  EXPECT_EQ(s["counters"]["rays"]["shadow"], 0);  // the Cornell box has no point light
  EXPECT_TRUE(s["solver"]["converged"].get<bool>());
  EXPECT_EQ(read_json(solution)["patches"], s["patches"]);

  const std::string render_stats = temp("cornell.render.json");
  const CliResult r = run_cli("render " + cornell() + " --radiosity " + solution +
                              " --res 16 16 --stats " + render_stats);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = read_json(render_stats);
  // Diffuse walls without highlights: the second pass traces eye rays and nothing else.
  for (const auto& [name, value] : j["rays"].items()) {
    if (name == "eye" || name == "eye_hit") continue;
    EXPECT_EQ(value, 0) << name;
  }
  EXPECT_EQ(j["rays"]["eye"], 16 * 16);
  EXPECT_EQ(j["radiosity"]["patches"], s["patches"]);
  EXPECT_EQ(run_cli("render " + cornell() + " --radiosity " + solution +
                    " --radiosity-flat --res 8 8").exit_code, 0);
  // Hemicubes drawn by the z-buffer's item buffer.
  const CliResult hemicube = run_cli("radiosity " + cornell() + " --patches 100 --hemicube 16 " +
                                     "--accel zbuffer -o " + temp("hemicube.json"));
  ASSERT_EQ(hemicube.exit_code, 0) << hemicube.err;
  EXPECT_EQ(read_json(temp("hemicube.json"))["form_factors"]["hemicube"], 16);
}

TEST(CliRadiosity, RefusesWhatItCannotServeInOneLine) {
  const std::string solution = temp("refuse.json");
  ASSERT_EQ(run_cli("radiosity " + cornell() + " --patches 40 --rays 1 -o " + solution).exit_code, 0);

  // A solution belongs to its scene.
  const std::string other = temp("tetra.nff");
  ASSERT_EQ(run_cli("gen tetra --size 1 -o " + other).exit_code, 0);
  const CliResult wrong = run_cli("render " + other + " --radiosity " + solution);
  EXPECT_EQ(wrong.exit_code, 1);
  EXPECT_NE(wrong.err.find("solved for another scene"), std::string::npos) << wrong.err;

  // A damaged solution file is named with its line.
  std::ifstream in(solution);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::string damaged = temp("damaged.json");
  std::ofstream(damaged) << text.substr(0, text.size() - 40);
  const CliResult bad = run_cli("render " + cornell() + " --radiosity " + damaged);
  EXPECT_EQ(bad.exit_code, 1);
  EXPECT_NE(bad.err.find(damaged + ":"), std::string::npos) << bad.err;

  const CliResult cap = run_cli("radiosity " + cornell() + " --patches 5000 --max-patches 100 -o " + solution);
  EXPECT_EQ(cap.exit_code, 1);
  EXPECT_NE(cap.err.find("--max-patches 100"), std::string::npos) << cap.err;
  const CliResult solver = run_cli("radiosity " + cornell() + " --solver jacobi -o " + solution);
  EXPECT_EQ(solver.exit_code, 2);
  EXPECT_NE(solver.err.find("--solver"), std::string::npos) << solver.err;
  EXPECT_EQ(run_cli("radiosity " + cornell() + " --patches 0 -o " + solution).exit_code, 2);
  EXPECT_EQ(run_cli("radiosity " + cornell() + " --rays 0 -o " + solution).exit_code, 2);
  const CliResult rays = run_cli("radiosity " + cornell() + " --rays 4000000000 -o " + solution);
  EXPECT_EQ(rays.exit_code, 2);  // its samples would not fit in memory
  EXPECT_NE(rays.err.find("--rays"), std::string::npos) << rays.err;
  EXPECT_EQ(run_cli("radiosity " + cornell() + " --hemicube 7 -o " + solution).exit_code, 2);
  EXPECT_EQ(run_cli("radiosity " + cornell() + " --tolerance 0 -o " + solution).exit_code, 2);
  EXPECT_EQ(run_cli("radiosity " + cornell() + " --accel no-such -o " + solution).exit_code, 2);
  EXPECT_EQ(run_cli("render " + cornell() + " --radiosity-flat").exit_code, 2);
  EXPECT_EQ(run_cli("render " + cornell() + " --radiosity " + solution + " --integrator path").exit_code, 2);

  // A scene with nothing diffuse to solve.
  const std::string dark = temp("dark.nff");
  std::ofstream(dark) << "v\nfrom 0 0 5\nat 0 0 0\nup 0 1 0\nangle 40\nhither 0.1\nresolution 8 8\n"
                         "f 1 1 1 0 0 0 0 0\np 3\n0 0 0\n1 0 0\n0 1 0\n";
  const CliResult none = run_cli("radiosity " + dark + " -o " + solution);
  EXPECT_EQ(none.exit_code, 1);
  EXPECT_NE(none.err.find(dark), std::string::npos) << none.err;
}

}  // namespace
}  // namespace cb::test
