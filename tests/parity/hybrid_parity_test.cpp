// `hybrid` against brute force over top-level density, refinement threshold, per-level
// resolution or λ, depth, assignment and mailbox settings.
#include <gtest/gtest.h>

#include "parity.hpp"

namespace cb::test {
namespace {

TEST(HybridParity, ThresholdDepthDensity) {
  const Scene s = random_scene(31, 400);
  const auto rays = random_rays(s, 32, 1500);
  for (double lambda : {0.05, 1.0})
    for (int threshold : {0, 4, 16})
      for (int max_depth : {0, 1, 4})
        CB_EXPECT_PARITY(s, rays, "hybrid",
                         (nlohmann::json{{"lambda", lambda},
                                         {"threshold", threshold},
                                         {"max_depth", max_depth}}));
}

TEST(HybridParity, LevelResolutionAssignmentMailbox) {
  const Scene s = random_scene(33, 400);
  const auto rays = random_rays(s, 34, 1500);
  const nlohmann::json level_res[] = {nlohmann::json::array(), {2}, {5, 3}, {1}};
  for (const auto& lr : level_res)
    for (const char* assign : {"exact", "bbox"})
      for (bool mailbox : {false, true})
        CB_EXPECT_PARITY(s, rays, "hybrid",
                         (nlohmann::json{{"resolution", {3, 2, 4}},
                                         {"level_resolution", lr},
                                         {"threshold", 3},
                                         {"assign", assign},
                                         {"mailbox", mailbox}}));
}

}  // namespace
}  // namespace cb::test
