#include "render/effects_plan.hpp"

#include <nlohmann/json.hpp>

namespace cb {

namespace {

std::string plural(std::size_t n, const char* one, const char* many) {
  return std::to_string(n) + " " + (n == 1 ? one : many);
}

// Materials that some primitive uses: an unused material cannot call for a ray.
std::vector<bool> used_materials(const Scene& scene) {
  std::vector<bool> used(scene.materials.size(), false);
  for (uint32_t id = 0; id < scene.prims.size(); ++id) {
    const uint32_t m = scene.material_of(id);
    if (m < used.size()) used[m] = true;
  }
  return used;
}

// Materials matching a property, split by whether they trace secondary rays.
struct MaterialCount {
  std::size_t traced = 0, untraced = 0, used = 0, unused = 0;
  std::size_t matching() const { return traced + untraced; }
};

template <class Pred>
MaterialCount count_materials(const Scene& scene, const std::vector<bool>& used, Pred pred) {
  MaterialCount c;
  for (std::size_t i = 0; i < scene.materials.size(); ++i) {
    if (!used[i]) {
      ++c.unused;
      continue;
    }
    ++c.used;
    const Material& m = scene.materials[i];
    if (pred(m)) ++(m.raytrace ? c.traced : c.untraced);
  }
  return c;
}

// "2 of 7 materials have ks > 0" / "no material has kt > 0", noting unused materials.
std::string material_reason(std::size_t matching, const MaterialCount& c, const std::string& what) {
  std::string s = matching == 0
                      ? "no material has " + what
                      : std::to_string(matching) + " of " + plural(c.used, "material", "materials") +
                            (matching == 1 ? " has " : " have ") + what;
  if (c.unused > 0) s += " (" + plural(c.unused, "unused material", "unused materials") + " ignored)";
  return s;
}

// Reason for a secondary-ray type: selective ray tracing (raytrace = false) spawns none.
std::string traced_reason(const MaterialCount& c, const std::string& what) {
  std::string s = material_reason(c.traced, c, what);
  if (c.untraced > 0) s += "; " + std::to_string(c.untraced) + " more with raytrace off";
  return s;
}

std::string not_rendered(std::size_t n, const char* one, const char* many) {
  if (n == 0) return std::string("scene has no ") + many;
  return "not rendered yet (scene has " + plural(n, one, many) + ")";
}

}  // namespace

const std::string& EffectsPlan::reason(const std::string& effect) const {
  static const std::string none;
  for (const auto& [name, why] : reasons)
    if (name == effect) return why;
  return none;
}

EffectsPlan plan_effects(const Scene& scene, bool spd_mode) {
  EffectsPlan p;
  const std::vector<bool> used = used_materials(scene);

  for (uint32_t i = 0; i < scene.materials.size(); ++i)
    if (used[i] && !scene.materials[i].raytrace) p.local_only.push_back({i, scene.materials[i].name, 0});
  for (uint32_t id = 0; id < scene.prims.size(); ++id)
    for (EffectsPlan::LocalOnly& l : p.local_only) l.primitives += scene.material_of(id) == l.material;

  const std::size_t lights = scene.lights.size();
  p.shadow = lights > 0;
  p.reasons.emplace_back("shadow", lights > 0 ? plural(lights, "light", "lights") : "no lights");

  // Transmissive materials reflect too: in SPD mode every hit on one spawns a reflection
  // ray, otherwise total internal reflection turns the transmitted ray into one.
  const MaterialCount mirror =
      count_materials(scene, used, [](const Material& m) { return m.ks > 0.0f; });
  const MaterialCount clear_only = count_materials(
      scene, used, [](const Material& m) { return !(m.ks > 0.0f) && m.kt > 0.0f; });
  p.reflection = mirror.traced + clear_only.traced > 0;
  std::string why = traced_reason(mirror, "ks > 0");
  if (clear_only.traced > 0)
    why += "; " + std::to_string(clear_only.traced) + " more with kt > 0 " +
           (spd_mode ? "(SPD mode: every hit reflects)" : "(total internal reflection)");
  p.reasons.emplace_back("reflection", why);

  const MaterialCount refr =
      count_materials(scene, used, [](const Material& m) { return m.kt > 0.0f; });
  p.refraction = refr.traced > 0;
  p.reasons.emplace_back("refraction", traced_reason(refr, "kt > 0"));

  // A transmissive blocker attenuates light whether or not its surface traces rays.
  p.transmissive_shadows = p.shadow && refr.matching() > 0;
  p.reasons.emplace_back("transmissive_shadows",
                         !p.shadow ? std::string("no shadow rays")
                                   : material_reason(refr.matching(), refr, "kt > 0") +
                                         (p.transmissive_shadows ? ": shadow rays pass through them"
                                                                 : ": shadow rays use any-hit"));

  std::size_t moving = 0;
  for (const Motion& m : scene.motions)
    if (m.velocity != Vec3(0.0f)) ++moving;
  const MaterialCount glossy = count_materials(scene, used, [](const Material& m) {
    return m.glossy_exponent > 0.0f || m.translucency_exponent > 0.0f;
  });
  p.reasons.emplace_back("area_light", not_rendered(scene.area_lights.size(), "area light",
                                                    "area lights"));
  p.reasons.emplace_back("glossy", glossy.matching() == 0
                                       ? std::string("scene has no glossy or translucent materials")
                                       : not_rendered(glossy.matching(), "glossy material",
                                                      "glossy materials"));
  p.reasons.emplace_back("depth_of_field", scene.camera.aperture > 0.0f
                                               ? "not rendered yet (camera aperture > 0)"
                                               : "pinhole camera (aperture 0)");
  p.reasons.emplace_back("motion_blur", not_rendered(moving, "moving primitive",
                                                     "moving primitives"));
  p.reasons.emplace_back("environment_map", scene.environment_map.empty()
                                                ? "scene has no environment map"
                                                : "not rendered yet (scene has one)");
  return p;
}

nlohmann::json to_json(const EffectsPlan& plan) {
  const std::pair<const char*, bool> flags[] = {
      {"shadow", plan.shadow},
      {"reflection", plan.reflection},
      {"refraction", plan.refraction},
      {"transmissive_shadows", plan.transmissive_shadows},
      {"area_light", plan.area_light},
      {"glossy", plan.glossy},
      {"depth_of_field", plan.depth_of_field},
      {"motion_blur", plan.motion_blur},
      {"environment_map", plan.environment_map},
  };
  nlohmann::json j = nlohmann::json::object();
  for (const auto& [name, on] : flags) j[name] = {{"enabled", on}, {"reason", plan.reason(name)}};
  j["local_only"] = nlohmann::json::array();
  for (const EffectsPlan::LocalOnly& l : plan.local_only)
    j["local_only"].push_back(
        {{"material", l.material}, {"name", l.name}, {"primitives", l.primitives}});
  return j;
}

}  // namespace cb
