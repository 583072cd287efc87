// Hard case 6, degenerate primitives: zero-area triangles, collinear polygons, zero-radius
// spheres and cones whose ends coincide. The loaders reject them with an InputError naming
// file and line; PrimitiveSet rejects what it cannot intersect; and where a scene built in code
// (or a kept zero-area SPD patch, which the loaders let through because SPD's teapot has
// them and its published counts include them) still holds zero-area triangles, they are never
// hit and never yield NaN.
#include <gtest/gtest.h>

#include "core/error.hpp"
#include "io/json_scene.hpp"
#include "io/nff.hpp"
#include "stability_kit.hpp"

namespace cb::test {
namespace {

void expect_input_error(const std::string& nff, const std::string& words) {
  try {
    parse_nff(nff, "bad.nff");
    ADD_FAILURE() << "accepted: " << nff;
  } catch (const InputError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("bad.nff:2"), std::string::npos) << msg;
    EXPECT_NE(msg.find(words), std::string::npos) << msg;
  }
}

TEST(DegeneratePrimitives, LoadersRejectThemWithFileAndLine) {
  expect_input_error("s 0 0 0 1\np 3\n0 0 0\n1 1 1\n2 2 2\n", "zero area");          // triangle
  expect_input_error("s 0 0 0 1\np 5\n0 0 0\n1 0 0\n2 0 0\n3 0 0\n4 0 0\n", "zero area");
  expect_input_error("s 0 0 0 1\ns 1 2 3 0\n", "radius must not be zero");
  expect_input_error("s 0 0 0 1\nc 1 1 1 1 1 1 1 0.5\n", "base and apex coincide");
}

// Scenes built in code bypass the loaders: PrimitiveSet rejects what it cannot intersect.
TEST(DegeneratePrimitives, PrimitiveSetRejectsWhatItCannotIntersect) {
  auto rejected = [](auto add) {
    Scene s;
    s.add_material(Material{});
    add(s);
    EXPECT_THROW(PrimitiveSet{s}, InputError);
  };
  rejected([](Scene& s) {
    const Vec3 line[4] = {{0, 0, 0}, {1, 1, 1}, {2, 2, 2}, {3, 3, 3}};
    s.add_polygon(line, 4, 0, Side::both);
  });
  rejected([](Scene& s) { s.add(Sphere{Vec3(1.0f), 0.0f, 0, Side::both}); });
  rejected([](Scene& s) { s.add(Cone{Vec3(1.0f), 0.3f, Vec3(1.0f), 0.2f, 0, Side::both}); });
}

// Zero-area triangles, which code (or a kept zero-area patch) can put in a scene: never hit.
TEST(DegeneratePrimitives, NeverHitNeverNaN) {
  Scene s;
  s.add_material(Material{});
  Rng rng(6);
  std::vector<std::pair<Vec3, Vec3>> segments;  // where the degenerate ones lie
  for (int i = 0; i < 60; ++i) {
    // Multiples of 1/16 with small numerators: collinear exactly, in float too.
    const Vec3 a = Vec3(float(rng.below(33)), float(rng.below(33)), float(rng.below(33))) / 16.0f -
                   Vec3(1.0f);
    const Vec3 e(float(rng.below(5)) + 1, float(rng.below(5)), float(rng.below(5)) - 2);
    const Vec3 b = a + e / 8.0f;
    Triangle t;
    switch (i % 3) {
      case 0: t.v[0] = a, t.v[1] = a + e / 16.0f, t.v[2] = b; break;  // collinear
      case 1: t.v[0] = a, t.v[1] = a, t.v[2] = b; break;               // two vertices equal
      default: t.v[0] = t.v[1] = t.v[2] = a;                            // a point
    }
    t.side = Side::both;
    s.add(t);
    segments.push_back({a, i % 3 == 2 ? a : b});
  }
  // Exactly collinear in float too: axis-aligned with small integer coordinates.
  Triangle exact;
  exact.v[0] = Vec3(0, 0, 2), exact.v[1] = Vec3(1, 0, 2), exact.v[2] = Vec3(3, 0, 2);
  exact.side = Side::both;
  s.add(exact);
  segments.push_back({exact.v[0], exact.v[2]});
  const uint32_t degenerate = uint32_t(s.prims.size());
  // One proper triangle behind everything, so strategies have something real to find.
  Triangle wall;
  wall.v[0] = Vec3(-5, -5, -4), wall.v[1] = Vec3(5, -5, -4), wall.v[2] = Vec3(0, 5, -4);
  wall.side = Side::both;
  s.add(wall);

  std::vector<Ray> rays;
  for (int i = 0; i < 20000; ++i) {
    const auto& [a, b] = segments[rng.below(uint32_t(segments.size()))];
    const Vec3 target = i % 4 == 0 ? a : a + float(rng.uniform()) * (b - a);
    Ray r;
    r.org = target + Vec3(2.0 * rng.unit_vector());
    r.dir = target - r.org;
    rays.push_back(r);
  }
  for_each_variant("6 degenerate primitives", strategy_variants(), [&](const StrategyVariant& v,
                                                                      Tally& tally,
                                                                      std::string& note) {
    note = "hits on zero-area triangles (collinear, two equal vertices, a point), or NaN t; "
           "loaders and PrimitiveSet reject the other degenerate kinds with InputError";
    const BuiltStrategy st(s, v);
    for (const Ray& r : rays) {
      ++tally.rays;
      Hit h;
      if (st->intersect(r, h) && (h.prim < degenerate || !std::isfinite(h.t)))
        tally.fail("hit degenerate primitive " + std::to_string(h.prim) + " at t " +
                   std::to_string(h.t) + " " + describe(r));
    }
  });
}

}  // namespace
}  // namespace cb::test
