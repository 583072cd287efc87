// Loading and saving scenes by file name: the format follows the extension (.nff, .json, .obj
// to load; .nff, .json to save). Saving is atomic (see atomic_write.hpp).
#pragma once

#include <filesystem>
#include <string>

#include "io/scene_limits.hpp"
#include "scene/scene.hpp"

namespace cb {

// Scene::name is the file stem. Unknown extension: UsageError; missing, unreadable or bad
// file, or one beyond `limits`: InputError naming the path (and line, JSON path or limit).
Scene load_scene(const std::filesystem::path& path, const SceneLimits& limits = {});
void save_scene(const Scene& scene, const std::filesystem::path& path);

// The whole file as text; InputError naming the path when it cannot be read.
std::string read_text_file(const std::filesystem::path& path);

}  // namespace cb
