// What a render is asked to do: resolution, integrator and samples, SPD standard mode, ray-tree
// limits, effects switched off, threads, and which extra outputs to produce. Plain data shared
// by the CLI, the harness and the renderer.
#pragma once

#include <string>
#include <vector>

namespace cb {

class DiffuseRadiance;

enum class IntegratorKind : uint8_t {
  whitted,      // recursive ray tracing, one ray per pixel centre (SPD: four corners)
  distributed,  // Cook et al. 1984: pixel, area-light, lobe and lens sampling
  path,         // Kajiya 1986: path tracing with next-event estimation and Russian roulette
  cone,         // Amanatides 1984: one cone per pixel, its fragments composited front to back
};

struct RenderSettings {
  int width = 0, height = 0;  // 0 = the scene camera's (SPD mode: 512)
  bool spd = false;           // SPD standard procedure: corner rays, depth 5, no cutoff
  int max_depth = 5;          // deepest ray traced; the eye ray is depth 1
  float cutoff = 0.0f;        // adaptive depth control: skip children weighing less
  IntegratorKind integrator = IntegratorKind::whitted;
  int spp = 1;                 // samples per pixel: stratified and jittered; 1 = the pixel centre
  int light_samples = 0;       // samples per area light and shading point; 0 = each light's own
  bool uniform_lobes = false;  // glossy / translucent / diffuse directions uniform on the
                               // hemisphere instead of importance-sampled (to measure the gain)
  int reflection_map_width = 128;  // baked reflection maps: lat-long width (height = width / 2)
  // Effects of the plan switched off (names as in EffectsPlan: area_light, glossy,
  // depth_of_field, environment_map, reflection_map, diffuse): the ablation experiments.
  std::vector<std::string> disabled;
  int threads = 0;       // 0 = all
  bool count = true;     // counting variant of the strategy (needed for the heat map)
  bool progress = true;  // only shown when stderr is a terminal
  bool depth_image = false, prim_image = false, heat_image = false;
  // The radiosity second pass (Whitted only): diffuse light from this solution in place of the
  // ambient and diffuse terms; highlights, mirrors and refraction traced as usual. Not owned.
  const DiffuseRadiance* diffuse_radiance = nullptr;
};

// The settings a render runs with: SPD's standard procedure fixes the ray tree at depth 5 with
// no cutoff and, when no size is given, the image at 512 x 512; other settings pass unchanged.
inline RenderSettings with_spd_rules(RenderSettings s) {
  if (!s.spd) return s;
  s.max_depth = 5;
  s.cutoff = 0.0f;
  if (s.width == 0 && s.height == 0) s.width = s.height = 512;
  return s;
}

}  // namespace cb
