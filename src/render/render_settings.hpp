// What a render is asked to do: resolution, SPD standard mode, ray-tree limits, threads, and
// which extra outputs to produce. Plain data shared by the CLI, the harness and the renderer.
#pragma once

namespace cb {

struct RenderSettings {
  int width = 0, height = 0;  // 0 = the scene camera's (SPD mode: 512)
  bool spd = false;           // SPD standard procedure: corner rays, depth 5, no cutoff
  int max_depth = 5;          // deepest ray traced; the eye ray is depth 1
  float cutoff = 0.0f;        // adaptive depth control: skip children weighing less
  int threads = 0;            // 0 = all
  bool count = true;          // counting variant of the strategy (needed for the heat map)
  bool progress = true;       // only shown when stderr is a terminal
  bool depth_image = false, prim_image = false, heat_image = false;
};

}  // namespace cb
