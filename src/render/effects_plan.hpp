// The effects plan: which ray types and effects a scene calls for, derived from the scene alone
// (plus the SPD flag), each with a human-readable reason. The integrator spawns no ray of a
// type the plan excludes (DESIGN.md rule 5); `cullbench info` prints it.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "scene/scene.hpp"

namespace cb {

struct EffectsPlan {
  bool shadow = false;                // shadow rays to point lights
  bool reflection = false;            // mirror-reflection rays
  bool refraction = false;            // Snell refraction rays
  bool transmissive_shadows = false;  // shadow rays continue through kt > 0 blockers
  // Effects of the distributed ray tracer (issue 8); not rendered yet, so always false.
  bool area_light = false, glossy = false, depth_of_field = false, motion_blur = false,
       environment_map = false;
  // Selective ray tracing: the used materials with raytrace = false, whose surfaces are shaded
  // with local illumination only (no reflection or refraction ray leaves them), ascending.
  struct LocalOnly {
    uint32_t material;
    std::string name;
    std::size_t primitives;  // how many primitives use it
  };
  std::vector<LocalOnly> local_only;
  // effect name -> why it is on or off, in the order above.
  std::vector<std::pair<std::string, std::string>> reasons;

  const std::string& reason(const std::string& effect) const;  // "" if unknown
};

EffectsPlan plan_effects(const Scene& scene, bool spd_mode);

// {"shadow": {"enabled": true, "reason": "3 lights"}, ...}: every effect, on or off, and
// "local_only": [{"material": 2, "name": "lamp", "primitives": 12}, ...].
nlohmann::json to_json(const EffectsPlan& plan);

}  // namespace cb
