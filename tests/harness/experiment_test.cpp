// Experiment files: every mistake is one error naming the file and JSON path; grids expand to
// their cartesian product; $SPD scenes skip with a reason when the shared folder is absent.
#include "harness/experiment.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <string>

#include "accel/registry.hpp"
#include "core/error.hpp"
#include "harness_fixtures.hpp"
#include "test_support.hpp"

namespace cb {
namespace {

using test::experiment_error;
using test::experiment_from;
using test::tiny_experiment;

TEST(Experiment, TinyIsValid) {
  const Experiment e = experiment_from(tiny_experiment());
  EXPECT_EQ(e.name, "quick");
  ASSERT_EQ(e.scenes.size(), 1u);
  EXPECT_EQ(e.scenes[0].sizes, (std::vector<double>{50, 200}));
  ASSERT_EQ(e.strategies.size(), 2u);
  EXPECT_EQ(e.strategies[1].variants.size(), 2u);
  EXPECT_EQ(e.workloads[1].name, "shadow-16x16");
  EXPECT_EQ(e.repetitions, 2);
}

// Interleaved timing is the default; "interleave" takes a boolean and nothing else.
TEST(Experiment, InterleaveIsABooleanDefaultingToTrue) {
  nlohmann::json doc = tiny_experiment();
  EXPECT_TRUE(experiment_from(doc).interleave);
  doc["interleave"] = false;
  EXPECT_FALSE(experiment_from(doc).interleave);
  doc["interleave"] = 1;
  EXPECT_EQ(experiment_error(doc), "quick.json:1: /interleave: expected a boolean, got an integer");
  doc["interleave"] = "no";
  EXPECT_EQ(experiment_error(doc), "quick.json:1: /interleave: expected a boolean, got a string");
}

// Builds per cell: one unless asked, 1..100, an integer.
TEST(Experiment, BuildRepetitionsDefaultsToOneAndIsBounded) {
  nlohmann::json doc = tiny_experiment();
  EXPECT_EQ(experiment_from(doc).build_repetitions, 1);
  doc["build_repetitions"] = 5;
  EXPECT_EQ(experiment_from(doc).build_repetitions, 5);
  doc["build_repetitions"] = 0;
  EXPECT_EQ(experiment_error(doc), "quick.json:1: /build_repetitions: expected 1..100");
  doc["build_repetitions"] = 101;
  EXPECT_EQ(experiment_error(doc), "quick.json:1: /build_repetitions: expected 1..100");
  doc["build_repetitions"] = 2.5;
  EXPECT_EQ(experiment_error(doc),
            "quick.json:1: /build_repetitions: expected an integer, got a number");
}

// Warm-up time before a cell's timed builds: none unless asked, milliseconds in [0, 60000].
TEST(Experiment, BuildWarmupDefaultsToNoneAndIsBounded) {
  nlohmann::json doc = tiny_experiment();
  EXPECT_EQ(experiment_from(doc).build_warmup_ms, 0.0);
  doc["build_warmup_ms"] = 150;
  EXPECT_EQ(experiment_from(doc).build_warmup_ms, 150.0);
  doc["build_warmup_ms"] = -1;
  EXPECT_EQ(experiment_error(doc),
            "quick.json:1: /build_warmup_ms: expected milliseconds in [0, 60000]");
  doc["build_warmup_ms"] = "long";
  EXPECT_EQ(experiment_error(doc), "quick.json:1: /build_warmup_ms: expected a number, got a string");
}

TEST(Experiment, WrongParameterTypeNamesTheJsonPath) {
  nlohmann::json doc = tiny_experiment();
  doc["strategies"].push_back({{"name", "bvh"}, {"params", {{"leaf_size", "big"}}}});
  EXPECT_EQ(experiment_error(doc), "quick.json:1: /strategies/2/params/leaf_size: expected an integer, got a string");
  doc["strategies"][2]["params"]["leaf_size"] = {1, 2.5};
  EXPECT_EQ(experiment_error(doc), "quick.json:1: /strategies/2/params/leaf_size/1: expected an integer, got a number");
}

TEST(Experiment, UnknownKeysAreErrors) {
  nlohmann::json doc = tiny_experiment();
  doc["repetitons"] = 3;
  EXPECT_NE(experiment_error(doc).find("quick.json:1: /repetitons: unknown key"), std::string::npos);
  doc = tiny_experiment();
  doc["workloads"][0]["samples"] = 2;
  EXPECT_EQ(experiment_error(doc), "quick.json:1: /workloads/0: 'samples' and 'seed' are for diffuse workloads");
  doc = tiny_experiment();
  doc["workloads"][0]["patches"] = 100;
  EXPECT_EQ(experiment_error(doc), "quick.json:1: /workloads/0: 'patches' and 'shots' are for formfactor workloads");
  doc = tiny_experiment();
  doc["workloads"][0] = {{"type", "formfactor"}, {"resolution", {8, 8}}};
  EXPECT_EQ(experiment_error(doc), "quick.json:1: /workloads/0: a formfactor workload takes 'patches', 'shots' and 'samples' only");
  doc = tiny_experiment();
  doc["workloads"][0] = {{"type", "eye"}};
  EXPECT_EQ(experiment_error(doc), "quick.json:1: /workloads/0: missing 'resolution'");
  doc = tiny_experiment();
  doc["scenes"][0]["colour"] = "red";
  EXPECT_NE(experiment_error(doc).find("quick.json:1: /scenes/0/colour: unknown key"), std::string::npos);
}

TEST(Experiment, SourcePathsResolveAgainstTheSourceTreeWhereverTheFileIs) {
  nlohmann::json doc = tiny_experiment();
  doc["scenes"] = {{{"file", "$SRC/experiments/scenes/cornell.json"}}};
  const Experiment e = parse_experiment(doc.dump(), "copy.json", "/nonexistent", CB_SOURCE_DIR);
  ASSERT_EQ(e.scenes.size(), 1u);
  EXPECT_EQ(e.scenes[0].file, std::filesystem::path(CB_SOURCE_DIR) / "experiments/scenes/cornell.json");
  EXPECT_EQ(e.scenes[0].label, "cornell");
  doc["scenes"] = {{{"file", "$SRC/experiments/scenes/nowhere.json"}}};
  EXPECT_NE(experiment_error(doc).find("no such file"), std::string::npos);
}

TEST(Experiment, BadNamesFailBeforeAnyWork) {
  nlohmann::json doc = tiny_experiment();
  doc["strategies"][0]["name"] = "kd-tree";
  EXPECT_NE(experiment_error(doc).find("quick.json:1: /strategies/0/name: unknown strategy 'kd-tree'"), std::string::npos);
  doc = tiny_experiment();
  doc["strategies"][1]["params"] = {{"leaf_sise", 4}};
  EXPECT_NE(experiment_error(doc).find("/strategies/1/params/leaf_sise: strategy 'bvh': unknown parameter 'leaf_sise'"), std::string::npos);
  doc = tiny_experiment();
  doc["strategies"][1]["params"] = {{"builder", {"median", "octree"}}};
  EXPECT_NE(experiment_error(doc).find("/strategies/1/params/builder/1: strategy 'bvh': parameter 'builder' must be one of"), std::string::npos);
  doc = tiny_experiment();
  doc["scenes"][0]["generator"] = "bunny";
  EXPECT_NE(experiment_error(doc).find("/scenes/0/generator: unknown generator 'bunny'"), std::string::npos);
  doc = tiny_experiment();
  doc["baseline"] = "nope";
  EXPECT_NE(experiment_error(doc).find("/baseline: unknown strategy"), std::string::npos);
  doc = tiny_experiment();
  doc["workloads"][0]["type"] = "ambient";
  EXPECT_NE(experiment_error(doc).find("/workloads/0/type: unknown workload 'ambient'"), std::string::npos);
  doc = tiny_experiment();
  doc["scenes"][0]["file"] = "nowhere.nff";
  EXPECT_EQ(experiment_error(doc), "quick.json:1: /scenes/0: a scene needs exactly one of 'file' or 'generator'");
  doc = tiny_experiment();
  doc.erase("workloads");
  EXPECT_EQ(experiment_error(doc), "quick.json:1: /: missing key 'workloads'");
}

// The text as a person writes it: an error names the line of the value, syntax errors too.
TEST(Experiment, ErrorsNameTheLine) {
  const std::string text = R"({
  "scenes": [{"generator": "uniform", "sizes": [50]}],
  "strategies": [
    {"name": "bvh",
     "params": {"leaf_size": [1,
                              "x"]}}
  ],
  "workloads": [{"type": "eye", "resolution": [8, 8]}]
})";
  const auto error = [](const std::string& t) {
    return test::input_error(
        [&] { parse_experiment(t, "lines.json", CB_SOURCE_DIR, CB_SOURCE_DIR); });
  };
  EXPECT_EQ(error(text), "lines.json:6: /strategies/0/params/leaf_size/1: expected an integer, got a string");
  std::string duplicated = text;
  duplicated.replace(duplicated.find("\"x\""), 3, "2], \"leaf_size\": [3");
  EXPECT_EQ(error(duplicated), "lines.json:6: syntax error: duplicate key \"leaf_size\"");
  std::string cut = text.substr(0, text.find("\"workloads\""));
  EXPECT_EQ(error(cut), "lines.json:8: syntax error: unexpected end of input");
}

TEST(Experiment, GridIsTheCartesianProduct) {
  nlohmann::json doc = tiny_experiment();
  doc["strategies"] = {{{"name", "bvh"},
                        {"params", {{"builder", {"median", "lbvh", "sah-binned"}}, {"leaf_size", {1, 8}}, {"width", 4}}}}};
  const Experiment e = experiment_from(doc);
  ASSERT_EQ(e.strategies[0].variants.size(), 6u);
  std::set<std::string> seen;
  for (const auto& v : e.strategies[0].variants) {
    EXPECT_EQ(v["width"], 4);
    seen.insert(v["builder"].get<std::string>() + std::to_string(v["leaf_size"].get<int>()));
  }
  EXPECT_EQ(seen.size(), 6u);
}

// "builder": ["median", {"name": "sbvh", "max_duplication": [2, 1.2]}] is three variants: a list
// inside an option sweeps that parameter of the option.
TEST(Experiment, ChoicesWithParametersSweepTheirOwnParameters) {
  nlohmann::json doc = tiny_experiment();
  doc["strategies"] = {{{"name", "bvh"},
                        {"params", {{"builder", {"median", {{"name", "sbvh"}, {"max_duplication", {2, 1.2}}}}}}}},
                       {{"name", "bvh"}, {"params", {{"builder", "sbvh"}, {"sbvh.bins", {4, 8}}}}}};
  const Experiment e = experiment_from(doc);
  ASSERT_EQ(e.strategies[0].variants.size(), 3u);
  EXPECT_EQ(e.strategies[0].variants[0]["builder"], "median");
  EXPECT_EQ(e.strategies[0].variants[1]["builder"], nlohmann::json({{"name", "sbvh"}, {"max_duplication", 2}}));
  EXPECT_EQ(e.strategies[0].variants[2]["builder"]["max_duplication"], 1.2);
  ASSERT_EQ(e.strategies[1].variants.size(), 2u);
  EXPECT_EQ(e.strategies[1].variants[1]["sbvh.bins"], 8);
  // An option's parameter that the option does not take, and a name that moved, fail at load.
  doc["strategies"][0]["params"]["builder"] = {{"name", "median"}, {"bins", 4}};
  EXPECT_NE(experiment_error(doc).find("/strategies/0/params/builder: strategy 'bvh': builder 'median' takes no "
                                       "parameter 'bins' (it takes: none)"),
            std::string::npos);
  doc["strategies"][0]["params"] = {{"max_duplication", {2, 1.2}}};
  EXPECT_NE(experiment_error(doc).find("/strategies/0/params/max_duplication: strategy 'bvh': parameter "
                                       "'max_duplication' moved: use --param sbvh.max_duplication"),
            std::string::npos);
  doc["strategies"][0]["params"] = {{"builder", "median"}, {"sbvh.bins", 4}};
  EXPECT_NE(experiment_error(doc).find("applies to builder 'sbvh', but builder is 'median'"), std::string::npos);
}

TEST(Experiment, StarMeansEveryRegisteredStrategy) {
  nlohmann::json doc = tiny_experiment();
  doc["strategies"] = {{{"name", "*"}, {"exclude", {"embree"}}}};
  const Experiment e = experiment_from(doc);
  std::set<std::string> names;
  for (const auto& s : e.strategies) names.insert(s.name);
  EXPECT_TRUE(names.count("brute") && names.count("bvh") && names.count("bvh-sphere"));
  EXPECT_FALSE(names.count("embree"));
}

TEST(Experiment, OptionalStrategyAbsentFromRegistryIsDropped) {
  nlohmann::json doc = tiny_experiment();
  doc["strategies"].push_back({{"name", "no-such-strategy"}, {"optional", true}});
  EXPECT_EQ(experiment_from(doc).strategies.size(), 2u);
}

TEST(Experiment, SpdScenesSkipWithAReasonWhenAbsent) {
  nlohmann::json doc = tiny_experiment();
  doc["scenes"] = {{{"file", "$SPD/balls-s1.nff"}}};
  setenv("CB_SHARED_DIR", "/nonexistent/shared", 1);
  const Experiment e = experiment_from(doc);
  unsetenv("CB_SHARED_DIR");
  ASSERT_EQ(e.scenes.size(), 1u);
  EXPECT_NE(e.scenes[0].skip_reason.find("shared SPD scenes not found"), std::string::npos);
  EXPECT_EQ(e.scenes[0].family, "balls");
  EXPECT_EQ(e.scenes[0].sizes, std::vector<double>{1});
}

// Every experiment file the project ships, and the golden definition, load with today's names.
// A build without Embree (the sanitizer presets) refuses the files that compare with it, and
// only for that reason.
TEST(Experiment, ConeSpreadIsForConeWorkloadsAndBounded) {
  nlohmann::json doc = test::tiny_experiment();
  doc["workloads"] = {{{"type", "eye"}, {"resolution", {8, 8}}, {"spread", 2}}};
  EXPECT_NE(test::experiment_error(doc).find("'spread' is for cone workloads"), std::string::npos)
      << test::experiment_error(doc);
  for (const double bad : {0.0, -1.0, 2000.0}) {
    doc["workloads"] = {{{"type", "cone"}, {"resolution", {8, 8}}, {"spread", bad}}};
    EXPECT_NE(test::experiment_error(doc).find("expected a number in (0, 1000]"), std::string::npos)
        << bad << ": " << test::experiment_error(doc);
  }
  doc["workloads"] = {{{"type", "cone"}, {"resolution", {8, 8}}},
                      {{"type", "cone-render"}, {"resolution", {8, 8}}, {"max_depth", 3}}};
  const Experiment e = test::experiment_from(doc);
  EXPECT_EQ(e.workloads[0].type, WorkloadType::cone);
  EXPECT_EQ(e.workloads[0].name, "cone-8x8");
  EXPECT_EQ(e.workloads[0].spread, 1.0);
  EXPECT_EQ(e.workloads[1].type, WorkloadType::cone_render);
  EXPECT_EQ(e.workloads[1].name, "cone-render-8x8-d3");
  doc["workloads"] = {{{"type", "cone"}, {"resolution", {8, 8}}, {"max_depth", 3}}};
  EXPECT_NE(test::experiment_error(doc).find("are for whitted and cone-render workloads"),
            std::string::npos);
}

TEST(Experiment, RaySetsAreBoundedByThePixelLimit) {
  nlohmann::json doc = test::tiny_experiment();
  doc["workloads"] = {{{"type", "eye"}, {"resolution", {16384, 16384}}}};
  EXPECT_NE(test::experiment_error(doc).find(
                "268435456 rays per set (width x height), more than the limit of 67108864"),
            std::string::npos)
      << test::experiment_error(doc);
  doc["workloads"] = {{{"type", "diffuse"}, {"resolution", {1024, 1024}}, {"samples", 128}}};
  EXPECT_NE(test::experiment_error(doc).find("134217728 rays per set (width x height x samples)"),
            std::string::npos)
      << test::experiment_error(doc);
  doc["workloads"] = {{{"type", "diffuse"}, {"resolution", {1024, 1024}}, {"samples", 64}}};
  EXPECT_EQ(test::experiment_error(doc), "");
}

TEST(Experiment, ShippedExperimentsValidate) {
  const auto root = std::filesystem::path(CB_SOURCE_DIR);
  std::vector<std::filesystem::path> files = {root / "results" / "golden" / "definition.json"};
  for (const auto& entry : std::filesystem::directory_iterator(root / "experiments"))
    if (entry.path().extension() == ".json") files.push_back(entry.path());
  EXPECT_GE(files.size(), 10u);
  bool have_embree = false;
  for (const StrategyEntry& e : strategy_registry())
    if (e.name == "embree") have_embree = true;
  for (const auto& path : files) {
    try {
      load_experiment(path);
    } catch (const InputError& e) {
      const std::string message = e.what();
      const bool embree_missing =
          !have_embree && message.find("unknown strategy 'embree'") != std::string::npos;
      EXPECT_TRUE(embree_missing) << message;
    }
  }
}

}  // namespace
}  // namespace cb
