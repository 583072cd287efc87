// Parity of a strategy with brute force on the shared SPD scenes (skipped when absent): every
// generator at a moderate size with 32x32 eye rays plus random rays, and the SPD standard sizes
// with fewer rays, so each strategy's SPD test stays within a few seconds.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "io/scene_io.hpp"
#include "parity.hpp"

namespace cb::test {

inline void expect_spd_parity(const std::filesystem::path& spd, const std::string& strategy,
                              const std::vector<nlohmann::json>& settings, bool standard_sizes) {
  const char* moderate[] = {"balls-s3", "gears-s2", "mount-s4", "rings-s3", "teapot-s6",
                            "tetra-s5"};
  const char* standard[] = {"balls-s4", "gears-s4", "mount-s6", "rings-s7", "teapot-s12",
                            "tetra-s6"};
  for (const char* name : standard_sizes ? standard : moderate) {
    const Scene s = load_scene(spd / (std::string(name) + ".nff"));
    const int res = standard_sizes ? 12 : 32;
    auto rays = camera_rays(s, res, res);
    const auto more = random_rays(s, 7, standard_sizes ? 150 : 1000);
    rays.insert(rays.end(), more.begin(), more.end());
    for (const auto& params : settings) {
      SCOPED_TRACE(name);
      CB_EXPECT_PARITY(s, rays, strategy, params);
    }
  }
}

}  // namespace cb::test
