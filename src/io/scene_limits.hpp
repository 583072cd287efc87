// Limits on what a scene file may make cullbench allocate, so that a huge or hostile file gets
// a clear one-line error naming the limit (and the flag that raises it) instead of exhausting
// memory. Defaults are in README "Limits, sanitizers and fuzzing"; the CLI's --max-prims and
// --max-file-mb raise them.
#pragma once

#include <cstdint>
#include <filesystem>

#include "scene/scene.hpp"

namespace cb {

struct SceneLimits {
  // The generators' own ceiling (2e7 primitives, about 4 GB with a strategy built on them).
  uint64_t max_prims = 20'000'000;
  // Memory while parsing is bounded by the file size: each primitive takes bytes in the file.
  uint64_t max_file_mb = 1024;
};

// InputError "path: file is N MB, more than the limit of M MB (--max-file-mb)" when too big.
void check_file_size(const std::filesystem::path& path, const SceneLimits& limits);
// InputError naming the path, the count and --max-prims when the scene has too many primitives.
void check_prim_count(const Scene& scene, const std::filesystem::path& path,
                      const SceneLimits& limits);

}  // namespace cb
