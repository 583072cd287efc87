// What every fuzz target does with a scene that parsed: build each registered strategy (Embree
// aside) under small caps, trace eye rays and random rays, and abort on any disagreement with
// brute force, so that odd but valid geometry reaches the builders and traversals too.
#pragma once

#include <nlohmann/json.hpp>

#include "scene/scene.hpp"

namespace cb::fuzz {

// Scenes above these are skipped (they parse, but building 13 strategies on them would make
// each execution too slow to fuzz).
inline constexpr std::size_t kMaxPrims = 2000;
inline constexpr std::size_t kMaxPolygonVertices = 20000;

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

// exercise() for every configuration.
void exercise_all(const Scene& scene);

}  // namespace cb::fuzz
