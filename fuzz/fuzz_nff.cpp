// libFuzzer target: the NFF reader; a scene that parses goes through every strategy.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "core/error.hpp"
#include "exercise.hpp"
#include "io/nff.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, std::size_t size) {
  cb::Scene scene;
  try {
    scene = cb::parse_nff(std::string_view(reinterpret_cast<const char*>(data), size), "fuzz.nff");
  } catch (const cb::InputError&) {
    return 0;  // the clear one-line refusal a bad file must get
  }
  cb::fuzz::exercise_all(scene);
  return 0;
}
