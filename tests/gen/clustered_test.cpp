// clustered: exactly N primitives, far more concentrated than uniform ones, deterministic per
// seed.
#include <gtest/gtest.h>

#include <set>

#include "core/error.hpp"
#include "gen/generators.hpp"
#include "scene_compare.hpp"

namespace cb {
namespace {

// Cells of a 20^3 grid over [-1,1]^3 that hold at least one sphere centre.
std::size_t occupied_cells(const Scene& s) {
  std::set<int> cells;
  for (const Sphere& p : s.spheres) {
    const glm::ivec3 c = glm::clamp(glm::ivec3((p.center + 1.0f) * 10.0f), 0, 19);
    cells.insert(c.x + 20 * (c.y + 20 * c.z));
  }
  return cells.size();
}

TEST(Clustered, MakesExactlyNPrimitives) {
  for (double n : {1.0, 2.0, 999.0, 10000.0}) {
    EXPECT_EQ(generate("clustered", {.size = n}).spheres.size(), std::size_t(n));
    EXPECT_EQ(generate("clustered", {.size = n, .primitive = "triangle"}).triangles.size(),
              std::size_t(n));
  }
}

// 8000 uniform centres touch most of the 8000 cells; clustered ones only a small part.
TEST(Clustered, IsFarDenserThanUniform) {
  const std::size_t uniform = occupied_cells(generate("uniform", {.size = 8000}));
  const std::size_t clustered = occupied_cells(generate("clustered", {.size = 8000}));
  EXPECT_GT(uniform, 4000u);
  EXPECT_LT(clustered * 4, uniform) << clustered << " vs " << uniform;
}

TEST(Clustered, SeedDecides) {
  const auto a = test::Fingerprint(generate("clustered", {.size = 500, .seed = 2})).value();
  EXPECT_EQ(a, test::Fingerprint(generate("clustered", {.size = 500, .seed = 2})).value());
  EXPECT_NE(a, test::Fingerprint(generate("clustered", {.size = 500, .seed = 3})).value());
  EXPECT_EQ(generate("clustered", {.size = 500, .seed = 2}).name, "clustered-500-seed2");
}

TEST(Clustered, RejectsBadCounts) {
  for (double bad : {0.0, 3e7, 0.5}) EXPECT_THROW(generate("clustered", {.size = bad}), UsageError);
}

}  // namespace
}  // namespace cb
