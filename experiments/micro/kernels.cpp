// Kernel micro-benchmarks, so a change to one exact test or one traversal can be measured on
// its own: ray/box (slab), ray/sphere, ray/triangle, ray/polygon by vertex count, ray/cone, and
// every registered strategy traversing fixed eye-ray sets (timing and counting variants).
// Each benchmark loops over 1024 fixed rays aimed near the primitive (about half hit).
//   build/release/experiments/micro_kernels --benchmark_filter=polygon
// (The 3D-DDA step benchmark belongs with the grid strategy, not merged here yet.)
#include <benchmark/benchmark.h>

#include <cmath>
#include <map>
#include <memory>
#include <vector>

#include "core/ray_box.hpp"
#include "rays_near_origin.hpp"
#include "gen/generators.hpp"
#include "gen/random.hpp"
#include "accel/registry.hpp"
#include "scene/camera.hpp"
#include "scene/primitive_set.hpp"

namespace {

using namespace cb;

constexpr int kRays = 1024;

const std::vector<PreparedRay>& fixed_rays() {
  static const std::vector<PreparedRay> rays = micro::rays_near_origin(12345, kRays);
  return rays;
}

void ray_box(benchmark::State& state) {
  const Box3 box{Vec3(-1.0f), Vec3(1.0f)};
  int hits = 0;
  for (auto _ : state)
    for (const PreparedRay& r : fixed_rays()) {
      float tnear;
      hits += slab_test(box, r, r.tmax, tnear);
    }
  benchmark::DoNotOptimize(hits);
  state.SetItemsProcessed(state.iterations() * kRays);
}
BENCHMARK(ray_box);

// One primitive through PrimitiveSet's exact test (what every strategy calls).
void one_primitive(benchmark::State& state, const Scene& scene) {
  const PrimitiveSet prims(scene);
  NoStats stats;
  int hits = 0;
  for (auto _ : state)
    for (const PreparedRay& r : fixed_rays()) {
      Hit h;
      h.t = r.tmax;
      hits += prims.intersect(0, r, h, stats);
    }
  benchmark::DoNotOptimize(hits);
  state.SetItemsProcessed(state.iterations() * kRays);
}

Scene with_material() {
  Scene s;
  s.add_material(Material{});
  return s;
}

void ray_sphere(benchmark::State& state) {
  Scene s = with_material();
  s.add(Sphere{Vec3(0.0f), 1.0f, 0, Side::front});
  one_primitive(state, s);
}
BENCHMARK(ray_sphere);

void ray_triangle(benchmark::State& state) {
  Scene s = with_material();
  Triangle t;
  t.v[0] = Vec3(-1.0f, -1.0f, 0.1f), t.v[1] = Vec3(1.0f, -1.0f, -0.1f), t.v[2] = Vec3(0.0f, 1.0f, 0.0f);
  t.side = Side::both;
  s.add(t);
  one_primitive(state, s);
}
BENCHMARK(ray_triangle);

// A regular n-gon of radius 1 in the plane z = 0, triangulated once by PrimitiveSet.
void ray_polygon(benchmark::State& state) {
  Scene s = with_material();
  const int n = int(state.range(0));
  std::vector<Vec3> v;
  for (int i = 0; i < n; ++i) {
    const double a = 2.0 * 3.14159265358979323846 * i / n;
    v.emplace_back(float(std::cos(a)), float(std::sin(a)), 0.0f);
  }
  s.add_polygon(v.data(), uint32_t(n), 0, Side::both);
  one_primitive(state, s);
  state.SetLabel(std::to_string(n) + " vertices");
}
BENCHMARK(ray_polygon)->Arg(3)->Arg(4)->Arg(8)->Arg(16)->Arg(64)->Arg(144);

void ray_cone(benchmark::State& state) {
  Scene s = with_material();
  Cone c;
  c.base = Vec3(0.0f, 0.0f, -1.0f), c.apex = Vec3(0.0f, 0.0f, 1.0f);
  c.base_radius = 1.0f, c.apex_radius = state.range(0) ? 0.2f : 1.0f;  // cone or cylinder
  c.side = Side::both;
  s.add(c);
  one_primitive(state, s);
  state.SetLabel(state.range(0) ? "cone" : "cylinder");
}
BENCHMARK(ray_cone)->Arg(0)->Arg(1);

// Traversal: every registered strategy on fixed 128x128 eye-ray sets of generated scenes.
struct TraversalScene {
  Scene scene;
  std::unique_ptr<PrimitiveSet> prims;
  std::vector<Ray> rays;
};

const TraversalScene& traversal_scene(const std::string& generator, double size) {
  static std::map<std::pair<std::string, double>, std::unique_ptr<TraversalScene>> cache;
  auto& slot = cache[{generator, size}];
  if (!slot) {
    slot = std::make_unique<TraversalScene>();
    slot->scene = generate(generator, {size, 1, ""});
    slot->prims = std::make_unique<PrimitiveSet>(slot->scene);
    const CameraFrame frame(slot->scene.camera, 128, 128);
    for (int y = 0; y < 128; ++y)
      for (int x = 0; x < 128; ++x) slot->rays.push_back(frame.eye_ray(float(x), float(y)));
  }
  return *slot;
}

void traversal(benchmark::State& state, std::string strategy, std::string generator, double size, bool counting) {
  const TraversalScene& s = traversal_scene(generator, size);
  const auto st = make_strategy(strategy, nlohmann::json::object(), *s.prims);
  std::vector<Hit> hits(s.rays.size());
  Counters counters;
  for (auto _ : state) {
    if (counting) st->intersect(std::span<const Ray>(s.rays), std::span<Hit>(hits), counters);
    else st->intersect(std::span<const Ray>(s.rays), std::span<Hit>(hits));
    benchmark::DoNotOptimize(hits.data());
  }
  state.SetItemsProcessed(state.iterations() * int64_t(s.rays.size()));
  if (counting) state.counters["prim_tests_per_ray"] = double(counters.prim_tests()) / double(state.iterations() * s.rays.size());
}

const bool registered = [] {
  const std::pair<const char*, double> scenes[] = {{"uniform", 10000}, {"balls", 4}, {"tetra", 6}, {"stadium", 3}};
  for (const StrategyEntry& e : strategy_registry())
    for (const auto& [gen, size] : scenes)
      for (bool counting : {false, true}) {
        if (e.name == "brute" && std::string(gen) != "tetra") continue;  // 10^4+ primitives: too slow per pass
        const std::string name = "traversal/" + e.name + "/" + gen + "-" + std::to_string(int(size)) +
                                 (counting ? "/counting" : "/timing");
        benchmark::RegisterBenchmark(name.c_str(), traversal, e.name, std::string(gen), size, counting)
            ->Unit(benchmark::kMillisecond);
      }
  return true;
}();

}  // namespace

BENCHMARK_MAIN();
