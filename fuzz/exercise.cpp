// The render at the scene's resolution and the strategy sweep shared by the fuzz targets: a
// fixed list of configurations covering every builder, width, traversal, assignment and mailbox
// choice, each checked ray by ray and cone by cone against brute force with the test suite's
// parity checks.
#include "exercise.hpp"

#include <cstdio>
#include <cstdlib>

#include "core/error.hpp"
#include "io/scene_limits.hpp"
#include "parity.hpp"
#include "accel/registry.hpp"
#include "render/render.hpp"
#include "scene/primitive_set.hpp"

namespace cb::fuzz {

const std::vector<Config>& configs() {
  static const std::vector<Config> list = {
      {"bvh", {{"builder", "median"}}},
      {"bvh", {{"builder", {{"name", "sah-binned"}, {"bins", 4}}}}},
      {"bvh", {{"builder", "sah-sweep"}, {"leaf_size", 1}}},
      {"bvh", {{"builder", "goldsmith-salmon"}, {"goldsmith-salmon.insertion_order", "shuffled"}}},
      {"bvh", {{"builder", "lbvh"}}},
      {"bvh", {{"width", 4}}},
      {"bvh", {{"width", 8}, {"builder", "median"}}},
      {"bvh", {{"width", 4}, {"leaf_triangles", "inline"}, {"polygons", "triangles"}, {"any_hit_order", "nearest"}}},
      {"bvh", {{"width", 8}, {"leaf_triangles", "simd"}, {"leaf_size", 7}, {"packet", 8}}},
      {"bvh", {{"builder", {{"name", "sbvh"}, {"split_alpha", 0}}}, {"width", 8}, {"leaf_triangles", "simd"}, {"packet", 16}}},
      {"bvh", {{"width", 8}, {"leaf_triangles", "simd"}, {"packet", 16}, {"packet_leaves", "simd"}}},
      {"bvh-sphere", nlohmann::json::object()},
      {"grid", {{"mailbox", false}}},
      {"grid", {{"assign", "bbox"}, {"mailbox", true}}},
      {"kdtree", {{"builder", {{"name", "sah"}, {"empty_bonus", 0.2}}}, {"mailbox", false}}},
      {"kdtree", {{"builder", {{"name", "median"}, {"leaf_size", 1}}}, {"mailbox", true}}},
      {"octree", {{"leaf_size", 2}, {"split", "midpoint"}, {"mailbox", false}}},
      {"octree", {{"traversal", "point"}, {"split", "cost"}, {"assign", "bbox"}, {"mailbox", true}}},
      {"octree", {{"traversal", "neighbour"}, {"leaf_size", 1}}},
      {"hybrid", {{"mailbox", false}}},
      {"hybrid", {{"assign", "bbox"}, {"mailbox", true}, {"threshold", 2}}},
  };
  return list;
}

nlohmann::json with_small_caps(const std::string& strategy, nlohmann::json params) {
  if (!params.is_object()) return params;
  auto cap = [&](const char* key, int64_t most) {
    const auto it = params.find(key);
    if (it == params.end() || !it->is_number_integer() || it->get<int64_t>() > most)
      params[key] = most;
  };
  if (strategy == "grid" || strategy == "hybrid") cap("max_cells", int64_t(1) << 12);
  if (strategy == "octree" || strategy == "kdtree") cap("max_nodes", int64_t(1) << 11);
  if (strategy == "grid" || strategy == "hybrid" || strategy == "octree" || strategy == "kdtree")
    cap("max_refs", int64_t(1) << 14);
  return params;
}

bool exercise(const Scene& scene, const std::string& strategy, const nlohmann::json& params) {
  if (scene.primitive_count() > kMaxPrims || scene.polygon_vertices.size() > kMaxPolygonVertices)
    return false;
  std::vector<Ray> rays;
  for (const Ray& r : test::camera_rays(scene, 4, 3))
    if (is_valid(r)) rays.push_back(r);
  for (const Ray& r : test::random_rays(scene, 7, 12))
    if (is_valid(r)) rays.push_back(r);
  test::ParityReport report;
  try {
    report = test::check_parity(scene, rays, strategy, with_small_caps(strategy, params));
  } catch (const UsageError&) {
    return true;  // a cap or a parameter the input chose stopped the build: a clean refusal
  }
  if (report.closest_mismatch + report.occluded_mismatch + report.count_mismatch != 0) {
    std::fprintf(stderr, "cullbench fuzz: %s %s disagrees with brute force: %s\n",
                 strategy.c_str(), params.dump().c_str(), report.first_failure.c_str());
    std::abort();
  }
  // Cone queries on small scenes (brute force's exact fragments cost microseconds each).
  if (scene.primitive_count() > kMaxConePrims) return true;
  test::ConeParityReport cones;
  try {
    const std::vector<ConeQuery> queries = test::random_cones(scene, 9, kCones);
    cones = test::check_cone_parity(scene, queries, test::brute_cone_answers(scene, queries),
                                    strategy, with_small_caps(strategy, params));
  } catch (const UsageError&) {
    return true;  // as above, or a scene too large for finite cones about it
  }
  if (cones.mismatch != 0) {
    std::fprintf(stderr, "cullbench fuzz: %s %s disagrees with brute force on a cone: %s\n",
                 strategy.c_str(), params.dump().c_str(), cones.first_failure.c_str());
    std::abort();
  }
  return true;
}

void render_at_scene_resolution(const Scene& scene) {
  if (scene.primitive_count() > kMaxPrims || scene.polygon_vertices.size() > kMaxPolygonVertices)
    return;
  SceneLimits limits;
  limits.max_pixels = kMaxPixels;
  try {
    check_pixel_count(scene, "fuzz", limits);
  } catch (const InputError&) {
    return;  // the refusal `cullbench render` gives such a scene
  }
  // Brute force tests every primitive for each eye, reflection or refraction ray and each
  // shadow ray: a scene over the budget would exceed the fuzzer's time limit per input.
  const uint64_t pixels = uint64_t(scene.camera.width) * uint64_t(scene.camera.height);
  const uint64_t rays = pixels * 3 * (1 + scene.lights.size() + scene.area_lights.size());
  if (rays * scene.primitive_count() > kMaxRenderTests) return;
  const PrimitiveSet prims(scene);
  const auto brute = make_strategy("brute", nullptr, prims);
  RenderSettings settings;
  settings.max_depth = 2;
  settings.threads = 1;
  settings.progress = false;
  // Image files the scene names are not the renderer's allocations, and reading whatever path
  // an input gives is no test of it.
  settings.disabled = {"environment_map", "reflection_map"};
  render(scene, *brute, settings);
}

void exercise_all(const Scene& scene) {
  render_at_scene_resolution(scene);
  for (const Config& c : configs())
    if (!exercise(scene, c.name, c.params)) return;
}

}  // namespace cb::fuzz
