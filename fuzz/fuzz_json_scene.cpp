// libFuzzer target: the JSON scene reader; a scene that parses goes through every strategy.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "core/error.hpp"
#include "exercise.hpp"
#include "io/json_scene.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, std::size_t size) {
  cb::Scene scene;
  try {
    scene = cb::parse_json_scene(std::string_view(reinterpret_cast<const char*>(data), size),
                                 "fuzz.json");
  } catch (const cb::InputError&) {
    return 0;
  }
  cb::fuzz::exercise_all(scene);
  return 0;
}
