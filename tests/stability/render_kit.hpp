// Rendering helpers of the stability suite: small glass scenes without lights (so a pixel can
// never legitimately exceed the background's brightness) and the scan every test render gets.
#pragma once

#include <cmath>
#include <string>

#include "render/render.hpp"
#include "stability_kit.hpp"

namespace cb::test {

inline Material glass_material(float kt, float ks, float ior) {
  Material m;
  m.color = Vec3(0.0f);
  m.ka = m.kd = 0.0f;
  m.kt = kt, m.ks = ks, m.ior = ior;
  return m;
}

// Fails `tally` for every non-finite pixel, every pixel brighter than `max_value`, and for any
// sample the renderer had to replace. Returns the brightest channel seen.
inline double scan_render(const RenderResult& r, double max_value, Tally& tally,
                          const std::string& what) {
  double brightest = 0.0;
  if (r.nonfinite != 0) tally.fail(what + ": " + std::to_string(r.nonfinite) + " NaN/inf samples");
  for (const Vec3& p : r.image.pixels)
    for (int c = 0; c < 3; ++c) {
      ++tally.rays;
      if (!std::isfinite(p[c])) {
        tally.fail(what + ": non-finite pixel");
        continue;
      }
      brightest = std::max(brightest, double(p[c]));
      if (p[c] > max_value) tally.fail(what + ": pixel " + std::to_string(p[c]) + " above input");
    }
  return brightest;
}

}  // namespace cb::test
