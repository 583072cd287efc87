// terrain: 2·round(sqrt(N/2))² triangles plus the water polygon, an open grid whose interior
// edges are shared bit for bit, bounded heights, upward patch normals, seed-dependent.
#include <gtest/gtest.h>

#include <array>
#include <bit>
#include <cmath>
#include <map>

#include "core/error.hpp"
#include "gen/generators.hpp"
#include "scene_compare.hpp"

namespace cb {
namespace {

TEST(Terrain, TriangleCountIsCloseToTheSize) {
  for (double n : {2.0, 50.0, 1000.0, 20000.0, 100000.0}) {
    const Scene s = generate("terrain", {.size = n});
    const std::size_t grid = std::size_t(std::sqrt(n / 2) + 0.5);
    EXPECT_EQ(s.triangles.size(), 2 * grid * grid) << n;
    EXPECT_EQ(s.polygons.size(), 1u);
    if (n >= 1000) {
      EXPECT_NEAR(double(s.triangles.size()), n, 0.05 * n);
    }
  }
}

// Interior edges are used by two triangles in opposite directions with identical vertex bits;
// the 4n border edges by one.
TEST(Terrain, GridSharesVerticesBitForBit) {
  const Scene s = generate("terrain", {.size = 800});  // n = 20
  using Key = std::array<uint32_t, 4>;  // x, y bits of both ends (z must then agree too)
  std::map<Key, int> uses;
  std::map<std::array<uint32_t, 2>, uint32_t> height;
  for (const Triangle& t : s.triangles)
    for (int k = 0; k < 3; ++k) {
      const Vec3 a = t.v[k], b = t.v[(k + 1) % 3];
      auto lo = std::min(std::array{std::bit_cast<uint32_t>(a.x), std::bit_cast<uint32_t>(a.y)},
                         std::array{std::bit_cast<uint32_t>(b.x), std::bit_cast<uint32_t>(b.y)});
      auto hi = std::max(std::array{std::bit_cast<uint32_t>(a.x), std::bit_cast<uint32_t>(a.y)},
                         std::array{std::bit_cast<uint32_t>(b.x), std::bit_cast<uint32_t>(b.y)});
      ++uses[{lo[0], lo[1], hi[0], hi[1]}];
      const auto [it, fresh] =
          height.try_emplace({std::bit_cast<uint32_t>(a.x), std::bit_cast<uint32_t>(a.y)},
                             std::bit_cast<uint32_t>(a.z));
      EXPECT_EQ(it->second, std::bit_cast<uint32_t>(a.z));
    }
  int border = 0;
  for (const auto& [edge, n] : uses) {
    ASSERT_LE(n, 2);
    border += n == 1;
  }
  EXPECT_EQ(border, 4 * 20);
  EXPECT_EQ(height.size(), 21u * 21u);
}

TEST(Terrain, HeightsAreBoundedAndVaried) {
  const Scene s = generate("terrain", {.size = 20000});
  float lo = kInf, hi = -kInf;
  for (const Triangle& t : s.triangles)
    for (const Vec3& v : t.v) lo = std::fmin(lo, v.z), hi = std::fmax(hi, v.z);
  EXPECT_GE(lo, -0.7f);
  EXPECT_LE(hi, 0.7f);
  EXPECT_GT(hi - lo, 0.2f);
}

TEST(Terrain, PatchNormalsAreUnitAndUpward) {
  const Scene s = generate("terrain", {.size = 2000, .primitive = "patch"});
  for (const Triangle& t : s.triangles) {
    ASSERT_TRUE(t.has_normals);
    EXPECT_EQ(t.side, Side::both);
    const Vec3 face = glm::cross(t.v[1] - t.v[0], t.v[2] - t.v[0]);
    EXPECT_GT(face.z, 0.0f);  // counter-clockwise seen from above
    for (const Vec3& n : t.n) {
      EXPECT_NEAR(glm::length(n), 1.0f, 1e-6f);
      EXPECT_GT(n.z, 0.0f);
    }
  }
}

TEST(Terrain, SeedDecides) {
  const auto a = test::Fingerprint(generate("terrain", {.size = 500, .seed = 1})).value();
  EXPECT_EQ(a, test::Fingerprint(generate("terrain", {.size = 500, .seed = 1})).value());
  EXPECT_NE(a, test::Fingerprint(generate("terrain", {.size = 500, .seed = 2})).value());
}

TEST(Terrain, RejectsBadSizes) {
  for (double bad : {1.0, 2.1e7}) EXPECT_THROW(generate("terrain", {.size = bad}), UsageError);
}

}  // namespace
}  // namespace cb
