// Mrays/s of the BVH configurations against Embree (and brute force on small scenes), side by
// side in one process, on the shared SPD scenes at the size factor closest to 10,000 primitives:
// eye rays through the pixel centres at the scene's resolution. Run with
//   build/release/experiments/micro_bvh_throughput --benchmark_repetitions=5
//       --benchmark_report_aggregates_only=true
// Scenes come from ../shared/scenes/spd (skipped when absent).
#include <benchmark/benchmark.h>

#include <filesystem>
#include <map>
#include <memory>

#include "io/scene_io.hpp"
#include "harness/experiment.hpp"
#include "registry.hpp"
#include "scene/primitive_set.hpp"

namespace {

using namespace cb;

struct Loaded {
  Scene scene;
  std::unique_ptr<PrimitiveSet> prims;
  std::vector<Ray> eye;
};

Loaded& scene(const std::string& file) {
  static std::map<std::string, std::unique_ptr<Loaded>> cache;
  auto& slot = cache[file];
  if (!slot) {
    slot = std::make_unique<Loaded>();
    slot->scene = load_scene(cb::spd_dir(CB_SOURCE_DIR) / file);
    slot->prims = std::make_unique<PrimitiveSet>(slot->scene);
    const Camera& c = slot->scene.camera;
    const CameraFrame frame(c, c.width, c.height);
    for (int y = 0; y < c.height; ++y)
      for (int x = 0; x < c.width; ++x) slot->eye.push_back(frame.eye_ray(float(x), float(y)));
  }
  return *slot;
}

void run(benchmark::State& state, std::string file, std::string strategy, nlohmann::json params) {
  Loaded& s = scene(file);
  const auto st = make_strategy(strategy, params, *s.prims);
  std::vector<Hit> hits(s.eye.size());
  for (auto _ : state) {
    st->intersect(std::span<const Ray>(s.eye), std::span<Hit>(hits));
    benchmark::DoNotOptimize(hits.data());
  }
  state.counters["Mrays/s"] = benchmark::Counter(double(s.eye.size()) * state.iterations() / 1e6,
                                                 benchmark::Counter::kIsRate);
}

const char* kScenes[] = {"balls-s4.nff", "gears-s4.nff", "mount-s6.nff",
                         "rings-s7.nff", "teapot-s12.nff", "tetra-s6.nff"};

int register_all() {
  if (!std::filesystem::is_directory(cb::spd_dir(CB_SOURCE_DIR))) return 0;
  for (const char* f : kScenes) {
    const std::string file = f;
    auto add = [&](const std::string& label, const std::string& strategy, nlohmann::json p) {
      benchmark::RegisterBenchmark(("eye/" + file + "/" + label).c_str(), run, file, strategy, p)
          ->Unit(benchmark::kMillisecond)
          ->UseRealTime();
    };
    add("bvh-binned-w2", "bvh", {{"width", 2}});
    add("bvh-binned-w4", "bvh", {{"width", 4}});
    add("bvh-binned-w8", "bvh", {{"width", 8}});
    add("bvh-sweep-w8", "bvh", {{"builder", "sah-sweep"}, {"width", 8}});
    add("bvh-sphere-binned", "bvh-sphere", nlohmann::json::object());
#ifdef CB_HAVE_EMBREE
    add("embree", "embree", nlohmann::json::object());
#endif
  }
  return 0;
}

const int registered = register_all();

}  // namespace

BENCHMARK_MAIN();
