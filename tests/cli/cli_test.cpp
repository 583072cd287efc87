// The command line end to end: exit codes (0 ok, 1 bad input, 2 bad usage), one-line errors
// that name the file and line or the parameter, and the stats file's stable keys.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>

#include <nlohmann/json.hpp>

#include "run_cli.hpp"

namespace cb::test {
namespace {

std::filesystem::path temp(const std::string& name) {
  return std::filesystem::temp_directory_path() / ("cb_cli_" + name);
}

std::string write(const std::string& name, const std::string& text) {
  const auto p = temp(name);
  std::ofstream(p) << text;
  return p.string();
}

TEST(Cli, GenInfoRenderRoundTrip) {
  const std::string scene = temp("balls2.json").string();
  ASSERT_EQ(run_cli("gen balls --size 2 -o " + scene).exit_code, 0);
  const CliResult info = run_cli("info --json " + scene);
  ASSERT_EQ(info.exit_code, 0) << info.err;
  const auto j = nlohmann::json::parse(info.out);
  EXPECT_EQ(j["primitives"]["sphere"], 91);
  EXPECT_EQ(j["primitives"]["polygon"], 1);
  EXPECT_EQ(j["primitives"]["total"], 92);
  EXPECT_TRUE(j["effects"]["shadow"]["enabled"].get<bool>());

  const std::string stats = temp("balls2.stats.json").string();
  const CliResult r = run_cli("render " + scene + " --accel bvh --param width=4 --res 32 24 " +
                              "--threads 2 -o " + temp("balls2.png").string() + " --stats " + stats);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::ifstream in(stats);
  const auto s = nlohmann::json::parse(in);
  EXPECT_EQ(s["rays"]["eye"], 32 * 24);
  for (const char* k : {"eye_hit", "shadow", "reflection", "refraction"})
    EXPECT_TRUE(s["rays"].contains(k)) << k;
  EXPECT_GT(s["tests"]["prim_sphere"].get<uint64_t>(), 0u);
  // The same counters per query type, adding up to the totals.
  uint64_t node = 0;
  for (const char* q : {"eye", "shadow", "reflection", "refraction", "light_sample", "glossy",
                        "diffuse"})
    node += s["by_query"][q]["tests"]["node"].get<uint64_t>();
  EXPECT_EQ(node, s["tests"]["node"].get<uint64_t>());
  EXPECT_GT(s["by_query"]["shadow"]["tests"]["node"].get<uint64_t>(), 0u);
  EXPECT_EQ(s["by_query"]["shadow"]["rays"]["shadow"], s["rays"]["shadow"]);
  EXPECT_NE(r.out.find("by query  eye: bound "), std::string::npos) << r.out;
  EXPECT_EQ(s["accel"]["name"], "bvh");
  EXPECT_EQ(s["accel"]["params"]["width"], 4);
  EXPECT_EQ(s["image"]["width"], 32);
  EXPECT_EQ(s["threads"], 2);
  for (const char* k : {"input_ms", "build_ms", "render_ms"}) EXPECT_TRUE(s["time"].contains(k));
  EXPECT_TRUE(std::filesystem::exists(temp("balls2.png")));
}

TEST(Cli, BadInputNamesFileAndLineAndExitsOne) {
  const std::string bad = write("bad.nff", "b 0 0 0\ns 0 0 0 1\ns 0 0 nan 1\n");
  const CliResult r = run_cli("info " + bad);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("bad.nff:3"), std::string::npos) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << "one line: " << r.err;

  const std::string json = write("bad.json", R"({"materials": [{}], "primitives": [
  {"type": "sphere", "center": [0, 0, 0], "radius": 1},
  {"type": "sphere", "center": [0, 0], "radius": 1}
]}
)");
  const CliResult j = run_cli("info " + json);
  EXPECT_EQ(j.exit_code, 1);
  EXPECT_EQ(j.err,
            "cullbench: " + json + ":3: /primitives/1/center: expected an array of 3 numbers\n");

  const CliResult missing = run_cli("render /nonexistent/scene.nff");
  EXPECT_EQ(missing.exit_code, 1);
  EXPECT_NE(missing.err.find("/nonexistent/scene.nff"), std::string::npos) << missing.err;
}

TEST(Cli, SceneLimitFlagsRefuseAndRaise) {
  const std::string scene = write("limits.nff", "s 0 0 0 1\ns 3 0 0 1\ns 6 0 0 1\n");
  const CliResult refused = run_cli("info " + scene + " --max-prims 2");
  EXPECT_EQ(refused.exit_code, 1);
  EXPECT_NE(refused.err.find("--max-prims"), std::string::npos) << refused.err;
  EXPECT_EQ(run_cli("info " + scene + " --max-prims 3").exit_code, 0);
  const CliResult render = run_cli("render " + scene + " --res 4 4 --max-file-mb 1 --max-prims 2");
  EXPECT_EQ(render.exit_code, 1);
  EXPECT_NE(render.err.find("3 primitives"), std::string::npos) << render.err;
  EXPECT_EQ(run_cli("info " + scene + " --max-prims 0").exit_code, 2);  // not a positive number
}

TEST(Cli, ImageSizesAreBoundedByThePixelLimit) {
  const std::string scene = write("pixels.nff", "s 0 0 0 1\n");
  const CliResult zero = run_cli("render " + scene + " --res 0 10");
  EXPECT_EQ(zero.exit_code, 2);
  EXPECT_EQ(zero.err, "cullbench: --res: width and height must both be positive (got 0 10)\n");
  const CliResult huge = run_cli("render " + scene + " --res 60000 60000");
  EXPECT_EQ(huge.exit_code, 2);
  EXPECT_EQ(huge.err, "cullbench: --res: 60000 x 60000 is 3600000000 pixels, more than the limit "
                      "of 67108864 (raise it with --max-pixels)\n");
  EXPECT_EQ(run_cli("render " + scene + " --res 100 100 --max-pixels 9999").exit_code, 2);
  EXPECT_EQ(run_cli("render " + scene + " --res 100 100 --max-pixels 10000").exit_code, 0);
  const CliResult map = run_cli("render " + scene + " --res 8 8 --reflection-map-width 100000");
  EXPECT_EQ(map.exit_code, 2);
  EXPECT_NE(map.err.find("--reflection-map-width: a map of 100000 x 50000"), std::string::npos)
      << map.err;
  const CliResult depth = run_cli("render " + scene + " --res 8 8 --max-depth 100000");
  EXPECT_EQ(depth.exit_code, 2);
  EXPECT_NE(depth.err.find("max_depth must be in 1..64"), std::string::npos) << depth.err;

  const std::string big = write("pixels_big.nff", "v\nfrom 0 0 5\nat 0 0 0\nup 0 1 0\nangle 40\n"
                                                   "hither 0.1\nresolution 100000 100000\n"
                                                   "s 0 0 0 1\n");
  const CliResult file = run_cli("render " + big);
  EXPECT_EQ(file.exit_code, 1);
  EXPECT_NE(file.err.find(big + ": resolution 100000 x 100000"), std::string::npos) << file.err;
  EXPECT_NE(file.err.find("--max-pixels"), std::string::npos) << file.err;
  EXPECT_EQ(std::count(file.err.begin(), file.err.end(), '\n'), 1) << file.err;
  // Raised, the figure passes (and the bad depth after it is the error).
  EXPECT_EQ(run_cli("render " + big + " --max-pixels 10000000000 --max-depth 0").exit_code, 2);
  EXPECT_EQ(run_cli("render " + big + " --res 8 8").exit_code, 0);  // --res replaces it
  EXPECT_EQ(run_cli("info " + big).exit_code, 0);  // describing it allocates nothing by it
}

TEST(Cli, MovingScenesAreRefusedUntilMotionBlurIsRendered) {
  const std::string scene = write("moving.json", R"({"materials": [{}], "primitives": [
  {"type": "sphere", "center": [0, 0, 0], "radius": 1},
  {"type": "sphere", "center": [3, 0, 0], "radius": 1}],
  "motions": [{"prim": 1, "velocity": [0, 1, 0]}]}
)");
  const CliResult r = run_cli("render " + scene + " --res 8 8");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(r.err, "cullbench: " + scene + ": 1 moving primitive ('motions'): motion blur is not "
                   "rendered yet; remove the motions to render the scene as it stands at time 0\n");
  const CliResult info = run_cli("info " + scene);
  EXPECT_EQ(info.exit_code, 0) << info.err;
  EXPECT_NE(info.out.find("not rendered yet (scene has 1 moving primitive)"), std::string::npos)
      << info.out;
  // A motion of velocity zero moves nothing: the scene renders.
  const std::string still = write("still.json", R"({"materials": [{}], "primitives": [
  {"type": "sphere", "center": [0, 0, 0], "radius": 1}],
  "motions": [{"prim": 0, "velocity": [0, 0, 0]}]}
)");
  EXPECT_EQ(run_cli("render " + still + " --res 8 8").exit_code, 0);
}

TEST(Cli, BadUsageExitsTwoAndNamesTheParameter) {
  const std::string scene = temp("tetra2.nff").string();
  ASSERT_EQ(run_cli("gen tetra --size 2 -o " + scene).exit_code, 0);
  const CliResult unknown = run_cli("render " + scene + " --accel no-such");
  EXPECT_EQ(unknown.exit_code, 2);
  EXPECT_NE(unknown.err.find("no-such"), std::string::npos);
  // An error about one parameter names its flag.
  const CliResult param =
      run_cli("render " + scene + " --accel bvh --param width=8 --param leaf_sise=3");
  EXPECT_EQ(param.exit_code, 2);
  EXPECT_EQ(param.err.rfind("cullbench: --param leaf_sise: ", 0), 0u) << param.err;
  EXPECT_NE(param.err.find("unknown parameter 'leaf_sise'"), std::string::npos) << param.err;
  const CliResult value = run_cli("build " + scene + " --accel bvh --param builder=magic");
  EXPECT_EQ(value.exit_code, 2);
  EXPECT_EQ(value.err.rfind("cullbench: --param builder: ", 0), 0u) << value.err;
  const CliResult kind = run_cli("build " + scene + " --accel bvh --param leaf_size=[1");
  EXPECT_EQ(kind.exit_code, 2);
  EXPECT_EQ(kind.err, "cullbench: --param leaf_size: syntax error: unexpected end of input\n");
  EXPECT_EQ(run_cli("render").exit_code, 2);
  EXPECT_EQ(run_cli("no-such-command").exit_code, 2);
  EXPECT_EQ(run_cli("render --help").exit_code, 0);
}

TEST(Cli, MonteCarloIntegratorsAndErrorAgainstAReference) {
  const std::string scene = temp("mc_balls.json").string();
  ASSERT_EQ(run_cli("gen balls --size 1 -o " + scene).exit_code, 0);
  const std::string ref = temp("mc_ref.exr").string(), stats = temp("mc.stats.json").string();
  const std::string base = "render " + scene + " --res 12 12 --integrator distributed --spp 2 ";
  ASSERT_EQ(run_cli(base + "-o " + ref).exit_code, 0);
  // The same render against itself: deterministic, so no error at all.
  const CliResult r = run_cli(base + "--reference " + ref + " --stats " + stats);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::ifstream in(stats);
  const auto j = nlohmann::json::parse(in);
  EXPECT_EQ(j["integrator"], "distributed");
  EXPECT_EQ(j["spp"], 2);
  EXPECT_EQ(j["error"]["rmse"], 0.0);
  EXPECT_EQ(j["rays"]["eye"], 12 * 12 * 2);
  const CliResult p = run_cli("render " + scene + " --res 12 12 --integrator path --spp 1 " +
                              "--reference " + ref);
  ASSERT_EQ(p.exit_code, 0) << p.err;
  EXPECT_NE(p.out.find("error: rmse"), std::string::npos);
  // The summary's rays line names the path tracer's diffuse rays.
  const std::size_t rays = p.out.find("  rays ");
  ASSERT_NE(rays, std::string::npos) << p.out;
  EXPECT_NE(p.out.substr(rays, p.out.find('\n', rays) - rays).find("  diffuse "), std::string::npos)
      << p.out;

  EXPECT_EQ(run_cli(base + "--reference " + temp("missing.exr").string()).exit_code, 1);
  EXPECT_EQ(run_cli(base + "--disable sparkle").exit_code, 2);
  EXPECT_EQ(run_cli(base + "--spd").exit_code, 2);
  EXPECT_EQ(run_cli("render " + scene + " --integrator magic").exit_code, 2);
  EXPECT_EQ(run_cli(base + "--spp 0").exit_code, 2);
}

// OpenImageIO is a module loaded on the first image read or written: commands without images
// run without it, and a missing module or an unknown format is a one-line input error.
TEST(Cli, ImageOutputsNeedTheImageModuleOnly) {
  const std::string scene = temp("module_balls.json").string();
  ASSERT_EQ(run_cli("gen balls --size 1 -o " + scene).exit_code, 0);
  const std::string render = "render " + scene + " --res 8 8 -o ";
  const CliResult unknown = run_cli(render + temp("out.nosuchformat").string());
  EXPECT_EQ(unknown.exit_code, 1);
  EXPECT_NE(unknown.err.find("out.nosuchformat: cannot write image: unknown image format"),
            std::string::npos)
      << unknown.err;

  ::setenv("CULLBENCH_IMAGE_MODULE", "/nonexistent/cb_image_module.so", 1);
  const CliResult missing = run_cli(render + temp("module.png").string());
  const CliResult accels = run_cli("accels");
  const CliResult info = run_cli("info " + scene);
  ::unsetenv("CULLBENCH_IMAGE_MODULE");
  EXPECT_EQ(missing.exit_code, 1);
  EXPECT_NE(missing.err.find("module.png: cannot write image: cannot load the image module"),
            std::string::npos)
      << missing.err;
  EXPECT_NE(missing.err.find("/nonexistent/cb_image_module.so"), std::string::npos) << missing.err;
  EXPECT_EQ(std::count(missing.err.begin(), missing.err.end(), '\n'), 1) << missing.err;
  EXPECT_FALSE(std::filesystem::exists(temp("module.png")));
  EXPECT_EQ(accels.exit_code, 0) << accels.err;
  EXPECT_EQ(info.exit_code, 0) << info.err;
}

TEST(Cli, AccelsListsTheRegistry) {
  const CliResult r = run_cli("accels --json");
  ASSERT_EQ(r.exit_code, 0);
  const auto j = nlohmann::json::parse(r.out);
  bool brute = false, bvh = false;
  for (const auto& e : j) {
    brute |= e["name"] == "brute";
    bvh |= e["name"] == "bvh";
  }
  EXPECT_TRUE(brute && bvh);
}

// Each builder's own parameters print under `builder`, with their defaults.
TEST(Cli, AccelsNestsEachBuildersParameters) {
  const CliResult r = run_cli("accels");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("\n    builder = \"sah-binned\""), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("\n        sbvh: "), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("\n            max_duplication = 2.0  "), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("\n        reinsert: "), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("\n            passes = 100  "), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find("\n    max_duplication"), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find("leaf_triangles"), std::string::npos) << r.out;
}

TEST(Cli, DottedParamsReachTheChosenBuilder) {
  const std::string scene = temp("tetra2b.nff").string();
  ASSERT_EQ(run_cli("gen tetra --size 2 -o " + scene).exit_code, 0);
  const CliResult r = run_cli("build " + scene + " --json --accel bvh --param builder=sbvh " +
                              "--param sbvh.max_duplication=1.5");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto info = nlohmann::json::parse(r.out);
  EXPECT_EQ(info["params"]["builder"]["name"], "sbvh");
  EXPECT_EQ(info["params"]["builder"]["max_duplication"], 1.5);
  const CliResult wrong = run_cli("build " + scene + " --accel bvh --param sbvh.max_duplication=1.5");
  EXPECT_EQ(wrong.exit_code, 2);
  EXPECT_NE(wrong.err.find("applies to builder 'sbvh', but builder is 'sah-binned'"), std::string::npos)
      << wrong.err;
  const CliResult moved = run_cli("build " + scene + " --accel bvh --param max_duplication=1.5");
  EXPECT_EQ(moved.exit_code, 2);
  EXPECT_NE(moved.err.find("moved: use --param sbvh.max_duplication=..."), std::string::npos) << moved.err;
}

TEST(Cli, BuildQualityAddsTheEndPointOverlapOfBvhsOnly) {
  const std::string scene = temp("balls2q.json").string();
  ASSERT_EQ(run_cli("gen balls --size 2 -o " + scene).exit_code, 0);
  const CliResult r = run_cli("build " + scene + " --json --quality --accel bvh --param builder=median");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto info = nlohmann::json::parse(r.out);
  EXPECT_GT(info["epo"].get<double>(), 0.0);
  EXPECT_GT(info["mean_leaf_size"].get<double>(), 1.0);
  const CliResult plain = run_cli("build " + scene + " --json --accel bvh --param builder=median");
  ASSERT_EQ(plain.exit_code, 0) << plain.err;
  EXPECT_FALSE(nlohmann::json::parse(plain.out).contains("epo"));
  EXPECT_EQ(nlohmann::json::parse(plain.out)["sah_cost"], info["sah_cost"]);
  const CliResult grid = run_cli("build " + scene + " --quality --accel grid");
  EXPECT_EQ(grid.exit_code, 2);
  EXPECT_NE(grid.err.find("--quality: strategy 'grid' has no quality metrics"), std::string::npos)
      << grid.err;
}

}  // namespace
}  // namespace cb::test
