// `grid` against brute force: closest hit (id and t bit for bit), occlusion and deterministic
// counts, over a grid of parameter settings on random scenes and rays.
#include <gtest/gtest.h>

#include "parity.hpp"

namespace cb::test {
namespace {

TEST(GridParity, LambdaSweep) {
  const Scene s = random_scene(11, 300);
  const auto rays = random_rays(s, 12, 3000);
  for (double lambda : {0.25, 1.0, 4.0, 16.0})
    for (const char* assign : {"exact", "bbox"})
      for (bool mailbox : {false, true})
        CB_EXPECT_PARITY(s, rays, "grid",
                         (nlohmann::json{{"lambda", lambda}, {"assign", assign},
                                         {"mailbox", mailbox}}));
}

TEST(GridParity, ExplicitResolutions) {
  const Scene s = random_scene(13, 200);
  const auto rays = random_rays(s, 14, 2000);
  for (auto res : {nlohmann::json{1, 1, 1}, nlohmann::json{1, 7, 2}, nlohmann::json{64, 64, 64},
                   nlohmann::json{200, 3, 150}})
    for (bool mailbox : {false, true})
      CB_EXPECT_PARITY(s, rays, "grid", (nlohmann::json{{"resolution", res}, {"mailbox", mailbox}}));
}

}  // namespace
}  // namespace cb::test
