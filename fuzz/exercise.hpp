// What every fuzz target does with a scene that parsed: render it at its own resolution as
// `cullbench render` would (behind the same pixel check), build each registered strategy (Embree
// aside) under small caps, trace eye rays and random rays, and abort on any disagreement with
// brute force, so that odd but valid geometry and cameras reach the renderer, the builders and
// the traversals too.
#pragma once

#include <nlohmann/json.hpp>

#include "scene/scene.hpp"

namespace cb::fuzz {

// Scenes above these are skipped (they parse, but building 13 strategies on them would make
// each execution too slow to fuzz).
inline constexpr std::size_t kMaxPrims = 2000;
// Cone parity: this many cones, on scenes of at most kMaxConePrims primitives.
inline constexpr int kCones = 6;
inline constexpr std::size_t kMaxConePrims = 256;
inline constexpr std::size_t kMaxPolygonVertices = 20000;
// The --max-pixels the render step runs with: small, so that every resolution the input gives
// is either refused by the check or rendered fast; a bound the check lets past would show.
inline constexpr uint64_t kMaxPixels = 1024;
// Scenes whose render would take more primitive tests than this skip the render step.
inline constexpr uint64_t kMaxRenderTests = 10'000'000;

// Every strategy configuration the targets try (name + parameters, caps not yet applied).
struct Config {
  const char* name;
  nlohmann::json params;
};
const std::vector<Config>& configs();

// `params` completed with the fuzzing caps: grid/octree/hybrid caps lowered to a few thousand
// cells, nodes and references (a larger value the input asks for is lowered too), so a build
// fails fast with its cap message instead of exhausting the fuzzer's time and memory limits.
nlohmann::json with_small_caps(const std::string& strategy, nlohmann::json params);

// Builds `strategy` with `params` on the scene and checks it against brute force on eye and
// random rays; aborts with a message on a mismatch. A build stopped by a cap (UsageError) is
// fine. Returns false when the scene was skipped as too large.
bool exercise(const Scene& scene, const std::string& strategy, const nlohmann::json& params);

// The pixel check of load_scene with kMaxPixels, then, if it passes, a Whitted render of depth
// 2 at the scene camera's resolution on brute force: what a scene's resolution sizes.
void render_at_scene_resolution(const Scene& scene);

// render_at_scene_resolution(), then exercise() for every configuration.
void exercise_all(const Scene& scene);

}  // namespace cb::fuzz
