// uniform: exactly N primitives of the chosen kind, inside the box, sized to the density,
// deterministic per seed.
#include <gtest/gtest.h>

#include "core/error.hpp"
#include "gen/generators.hpp"
#include "gen/scatter.hpp"
#include "scene_compare.hpp"

namespace cb {
namespace {

TEST(Uniform, MakesExactlyNSpheresInTheBox) {
  for (double n : {1.0, 7.0, 1000.0, 20000.0}) {
    const Scene s = generate("uniform", {.size = n});
    ASSERT_EQ(s.primitive_count(), std::size_t(n));
    ASSERT_EQ(s.spheres.size(), std::size_t(n));
    const float r = float(gen::scatter_radius(std::size_t(n)));
    for (const Sphere& p : s.spheres) {
      EXPECT_FLOAT_EQ(p.radius, r);
      EXPECT_TRUE((Box3{Vec3(-1.0f), Vec3(1.0f)}.contains(p.center)));
    }
  }
}

TEST(Uniform, TrianglesToo) {
  const Scene s = generate("uniform", {.size = 5000, .primitive = "triangle"});
  EXPECT_EQ(s.triangles.size(), 5000u);
  EXPECT_EQ(s.spheres.size(), 0u);
  EXPECT_EQ(s.name, "uniform-5000-triangle");
  const float reach = float(gen::scatter_radius(5000)) * 1.0001f;
  for (const Triangle& t : s.triangles) {
    // Vertices lie within the size of a centre inside the box.
    const Box3 grown{Vec3(-1.0f - reach), Vec3(1.0f + reach)};
    for (const Vec3& v : t.v) EXPECT_TRUE(grown.contains(v));
  }
}

// Points fill the box evenly: each octant holds about an eighth.
TEST(Uniform, FillsTheBoxEvenly) {
  const Scene s = generate("uniform", {.size = 16000, .seed = 9});
  int octant[8] = {};
  for (const Sphere& p : s.spheres)
    ++octant[(p.center.x > 0) | (p.center.y > 0) << 1 | (p.center.z > 0) << 2];
  for (int c : octant) EXPECT_NEAR(c, 2000, 200);
}

TEST(Uniform, SeedDecides) {
  const auto a = test::Fingerprint(generate("uniform", {.size = 300, .seed = 4})).value();
  EXPECT_EQ(a, test::Fingerprint(generate("uniform", {.size = 300, .seed = 4})).value());
  EXPECT_NE(a, test::Fingerprint(generate("uniform", {.size = 300, .seed = 5})).value());
}

TEST(Uniform, RejectsCountsOutsideOneToTwentyMillion) {
  for (double bad : {0.0, 2e7 + 1, 10.5})
    EXPECT_THROW(generate("uniform", {.size = bad}), UsageError);
}

}  // namespace
}  // namespace cb
