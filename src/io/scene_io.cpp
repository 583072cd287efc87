// Extension dispatch for loading and saving scenes, and reading a whole file into memory (the
// NFF reader's speed depends on parsing from one buffer).
#include "io/scene_io.hpp"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <memory>

#include "core/error.hpp"
#include "io/atomic_write.hpp"
#include "io/json_scene.hpp"
#include "io/nff.hpp"
#include "io/obj.hpp"

namespace cb {
namespace {

enum class Format { nff, json, obj };

std::string lower_extension(const std::filesystem::path& path) {
  std::string ext = path.extension().string();
  for (char& c : ext) c = char(std::tolower(static_cast<unsigned char>(c)));
  return ext;
}

Format format_of(const std::filesystem::path& path, bool saving) {
  const std::string ext = lower_extension(path);
  if (ext == ".nff") return Format::nff;
  if (ext == ".json") return Format::json;
  if (ext == ".obj" && !saving) return Format::obj;
  throw UsageError(path.string() + ": cannot " + (saving ? "save" : "load") + " scene format '" +
                   ext + "' (expected " + (saving ? ".nff or .json" : ".nff, .json or .obj") +
                   ")");
}

}  // namespace

std::string read_text_file(const std::filesystem::path& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec))
    throw InputError(path.string() + ": is a directory, not a scene file");
  std::unique_ptr<std::FILE, int (*)(std::FILE*)> f(std::fopen(path.c_str(), "rb"), &std::fclose);
  if (!f) throw InputError(path.string() + ": cannot open: " + std::strerror(errno));
  std::string text;
  char buf[1 << 16];
  std::size_t n;
  if (std::fseek(f.get(), 0, SEEK_END) == 0) {
    const long size = std::ftell(f.get());
    if (size > 0) text.reserve(std::size_t(size));
    std::rewind(f.get());
  }
  while ((n = std::fread(buf, 1, sizeof buf, f.get())) > 0) text.append(buf, n);
  if (std::ferror(f.get())) throw InputError(path.string() + ": read error: " + std::strerror(errno));
  return text;
}

Scene load_scene(const std::filesystem::path& path, const SceneLimits& limits) {
  const Format format = format_of(path, false);
  check_file_size(path, limits);
  const std::string text = read_text_file(path);
  Scene scene;
  switch (format) {
    case Format::nff: scene = parse_nff(text, path.string()); break;
    case Format::json: scene = parse_json_scene(text, path.string()); break;
    case Format::obj: scene = parse_obj(text, path.string(), path.parent_path()); break;
  }
  check_prim_count(scene, path, limits);
  scene.name = path.stem().string();
  return scene;
}

void save_scene(const Scene& scene, const std::filesystem::path& path) {
  switch (format_of(path, true)) {
    case Format::nff: write_file_atomically(path, write_nff(scene)); break;
    case Format::json: write_file_atomically(path, write_json_scene(scene)); break;
    case Format::obj: break;  // format_of rejects saving OBJ
  }
}

}  // namespace cb
