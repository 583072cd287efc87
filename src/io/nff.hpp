// NFF, the format of Eric Haines' Standard Procedural Databases (see ../shared/scenes/NFF.md and
// docs/scene-format.md for the mapping onto cb::Scene): a fast reader and an exact writer.
// The writer prints floats in shortest round-trip form, so reading its output gives
// bit-identical geometry; what NFF cannot say (area lights, motion, attenuation, ambient,
// environment, non-NFF material fields, sidedness NFF has no word for) is dropped and the
// file's header comment lists what was.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>

#include "scene/scene.hpp"

namespace cb {

// Throws InputError "filename:line: message" on any malformed, truncated or degenerate input.
Scene parse_nff(std::string_view text, const std::string& filename);

std::string write_nff(const Scene& scene);

// SPD's suggested intensity of each of L lights and of the ambient term: sqrt(L) / (2L)
// (L = 0 is treated as L = 1).
float nff_light_intensity(std::size_t light_count);

// The ambient weight ka NFF materials get: NFF has no ambient term, so this is the value SPD's
// own reader uses. (ka = 1 would add Ia·C again at every surface inside a glass sphere and
// turn mount's spheres white.)
inline constexpr float kNffAmbientWeight = 0.1f;

}  // namespace cb
