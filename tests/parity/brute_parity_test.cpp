// The parity machinery checked on itself: brute against brute must agree on every ray, and the
// random scenes must exercise every primitive type.
#include <gtest/gtest.h>

#include "parity.hpp"

namespace cb::test {
namespace {

TEST(Parity, BruteAgreesWithItselfOnRandomScenes) {
  const Scene s = random_scene(1, 200);
  for (int t = 0; t < kPrimTypeCount; ++t) EXPECT_GT(s.count(PrimType(t)), 0u);
  const auto rays = random_rays(s, 2, 3000);
  const auto report = check_parity(s, rays, "brute", nlohmann::json::object());
  EXPECT_EQ(report.closest_mismatch + report.occluded_mismatch + report.count_mismatch, 0u);
  // The rays must be a real workload: a good share hits something.
  EXPECT_GT(report.hits, report.rays / 5);
}

}  // namespace
}  // namespace cb::test
