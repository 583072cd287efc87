// libFuzzer target: the OBJ reader and, through `mtllib m.mtl`, the MTL reader. The input is
// the OBJ text, optionally followed by a line "#%mtl" and the text of m.mtl, which is written
// to a private directory for the reader to find.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string_view>

#include "core/error.hpp"
#include "exercise.hpp"
#include "io/obj.hpp"

namespace {

const std::filesystem::path& mtl_dir() {
  static const std::filesystem::path dir = [] {
    auto d = std::filesystem::temp_directory_path() / ("cb_fuzz_obj." + std::to_string(getpid()));
    std::filesystem::create_directories(d);
    return d;
  }();
  return dir;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, std::size_t size) {
  std::string_view text(reinterpret_cast<const char*>(data), size);
  std::string_view mtl;
  constexpr std::string_view kSplit = "\n#%mtl\n";
  if (const auto at = text.find(kSplit); at != std::string_view::npos) {
    mtl = text.substr(at + kSplit.size());
    text = text.substr(0, at + 1);
  }
  std::ofstream(mtl_dir() / "m.mtl", std::ios::binary | std::ios::trunc)
      .write(mtl.data(), std::streamsize(mtl.size()));
  cb::Scene scene;
  try {
    scene = cb::parse_obj(text, "fuzz.obj", mtl_dir());
  } catch (const cb::InputError&) {
    return 0;
  }
  cb::fuzz::exercise_all(scene);
  return 0;
}
