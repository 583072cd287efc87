// Build time of every BVH builder (box and sphere bounds) and both kd-tree builders against
// Embree, on generated terrains of N = 10^3 ... 10^6 triangles: build ms against N shows each
// builder's complexity. Embree, the BVH builders that run on oneTBB and the kd-tree's SAH
// builder use every core, the kd-tree's median builder one.
// Every iteration builds the strategy and then Embree at the matching quality (medium for the
// object-split builders, high for the spatial-split one), so the ratio `x_embree` is taken side
// by side on the same load. Run with
//   build/release/experiments/micro_bvh_build --benchmark_repetitions=3
//       --benchmark_report_aggregates_only=true
// Times include everything make_strategy does (primitive boxes, build, flattening, info()).
// bvh/sbvh-unbounded and bvh/sbvh-own-splits build the same trees as bvh/sbvh without its
// internal speed-ups (accel/bvh/variants.hpp: spatial_bound, binned_subtrees off).
#include <benchmark/benchmark.h>

#include <chrono>
#include <map>
#include <memory>

#include "gen/generators.hpp"
#include "accel/bvh/variants.hpp"
#include "accel/registry.hpp"
#include "scene/primitive_set.hpp"

namespace {

using namespace cb;

struct Generated {
  Scene scene;
  std::unique_ptr<PrimitiveSet> prims;
};

const PrimitiveSet& terrain(int n) {
  static std::map<int, std::unique_ptr<Generated>> cache;
  auto& slot = cache[n];
  if (!slot) {
    slot = std::make_unique<Generated>();
    GeneratorOptions o;
    o.size = n;
    slot->scene = generate("terrain", o);
    slot->prims = std::make_unique<PrimitiveSet>(slot->scene);
  }
  return *slot->prims;
}

double build_ms(const std::string& strategy, const nlohmann::json& params, const PrimitiveSet& p) {
  const auto t0 = std::chrono::steady_clock::now();
  auto s = strategy == "bvh" ? make_bvh_variant(p, params) : make_strategy(strategy, params, p);
  const auto t1 = std::chrono::steady_clock::now();
  benchmark::DoNotOptimize(s.get());
  s.reset();
  return std::chrono::duration<double, std::milli>(t1 - t0).count();
}

void run(benchmark::State& state, std::string strategy, nlohmann::json params, std::string quality) {
  const PrimitiveSet& p = terrain(int(state.range(0)));
  double ours = 0.0, reference = 0.0;
  for (auto _ : state) {
    const double ms = build_ms(strategy, params, p);
    state.SetIterationTime(ms / 1e3);
    ours += ms;
#ifdef CB_HAVE_EMBREE
    if (!quality.empty()) reference += build_ms("embree", {{"quality", quality}}, p);
#endif
  }
  const double it = double(state.iterations());
  state.counters["prims"] = p.size();
  state.counters["ms"] = ours / it;
  if (reference > 0.0) {
    state.counters["embree_ms"] = reference / it;
    state.counters["x_embree"] = ours / reference;
  }
}

int register_all() {
  struct Config {
    std::string label, strategy, builder, quality;
    nlohmann::json variant = nlohmann::json::object();  // bvh's internal switches
  };
  std::vector<Config> configs;
  for (const char* b : {"median", "sah-binned", "sah-sweep", "goldsmith-salmon", "lbvh", "sbvh"}) {
    const std::string quality = std::string(b) == "sbvh" ? "high" : "medium";
    configs.push_back({std::string("bvh/") + b, "bvh", b, quality});
    configs.push_back({std::string("bvh-sphere/") + b, "bvh-sphere", b, quality});
  }
  configs.push_back({"bvh/sbvh-unbounded", "bvh", "sbvh", "high", {{"spatial_bound", false}}});
  configs.push_back({"bvh/sbvh-own-splits", "bvh", "sbvh", "high", {{"binned_subtrees", false}}});
  for (const char* b : {"sah", "median"})
    configs.push_back({std::string("kdtree/") + b, "kdtree", b, "medium"});
#ifdef CB_HAVE_EMBREE
  configs.push_back({"embree/medium", "embree", "", ""});
  configs.push_back({"embree/high", "embree", "", ""});
#endif
  for (const Config& c : configs) {
    nlohmann::json params = c.variant;
    if (!c.builder.empty()) params["builder"] = c.builder;
    if (c.strategy == "embree") params["quality"] = c.label.substr(c.label.find('/') + 1);
    benchmark::RegisterBenchmark(("build/" + c.label).c_str(), run, c.strategy, params, c.quality)
        ->RangeMultiplier(10)
        ->Range(1000, 1000000)
        ->Unit(benchmark::kMillisecond)
        ->UseManualTime()
        ->MinTime(0.2);
  }
  return 0;
}

const int registered = register_all();

}  // namespace

BENCHMARK_MAIN();
