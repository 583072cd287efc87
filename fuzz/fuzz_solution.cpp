// libFuzzer target: radiosity solution files (docs/radiosity.md). An input that parses is
// matched against a small closed room, as `render --radiosity` matches it against its scene;
// the few that match (the seed corpus's own) are rendered from at a tiny size.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "accel/registry.hpp"
#include "core/error.hpp"
#include "io/json_scene.hpp"
#include "radiosity/radiance_field.hpp"
#include "radiosity/solution_file.hpp"
#include "render/render.hpp"

namespace {

// The room the seed corpus's solution (corpus/solution/room.json) was solved for, by
// `cullbench radiosity` on this scene with --patches 12 --rays 2.
const cb::Scene& room() {
  static const cb::Scene scene = cb::parse_json_scene(
      "{\"format\":\"cullbench-scene\",\"version\":1,\"camera\":{\"from\":[0.5,0.5,0.9],\"at\":"
      "[0.5,0.5,0],\"up\":[0,1,0],\"fov_deg\":60,\"hither\":0.01,\"width\":4,\"height\":4},\"ma"
      "terials\":[{\"name\":\"glow\",\"color\":[1,1,1],\"kd\":0.5,\"emission\":[0.25,0.25,0.25]"
      "}],\"primitives\":[{\"type\":\"polygon\",\"vertices\":[[0,0,0],[1,0,0],[1,1,0],[0,1,0]],"
      "\"material\":0},{\"type\":\"polygon\",\"vertices\":[[0,0,1],[0,1,1],[1,1,1],[1,0,1]],\"m"
      "aterial\":0},{\"type\":\"polygon\",\"vertices\":[[0,0,0],[0,0,1],[1,0,1],[1,0,0]],\"mate"
      "rial\":0},{\"type\":\"polygon\",\"vertices\":[[0,1,0],[1,1,0],[1,1,1],[0,1,1]],\"materia"
      "l\":0},{\"type\":\"polygon\",\"vertices\":[[0,0,0],[0,1,0],[0,1,1],[0,0,1]],\"material\""
      ":0},{\"type\":\"polygon\",\"vertices\":[[1,0,0],[1,0,1],[1,1,1],[1,1,0]],\"material\":0}"
      "]}",
      "room.json");
  return scene;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, std::size_t size) {
  try {
    const cb::SavedSolution saved = cb::parse_solution(
        std::string_view(reinterpret_cast<const char*>(data), size), "fuzz.json");
    if (saved.patches > 5000) return 0;  // a mesh this room cannot make: refused below anyway
    const cb::Mesh mesh = cb::mesh_for_solution(room(), saved, "fuzz.json");
    const cb::RadianceField field(room(), mesh, saved.radiance, true);
    const cb::PrimitiveSet prims(room());
    const auto strategy = cb::make_strategy("bvh", nlohmann::json::object(), prims);
    cb::RenderSettings settings;
    settings.diffuse_radiance = &field;
    settings.progress = false;
    cb::render(room(), *strategy, settings);
  } catch (const cb::InputError&) {
  } catch (const cb::UsageError&) {
  }
  return 0;
}
