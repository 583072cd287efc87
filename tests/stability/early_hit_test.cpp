// Hard case 9, early hit acceptance: big primitives (slanted quads nearly parallel to the rays,
// a huge sphere) overlap many cells / nodes, so a traversal meets them long before the point
// where the ray hits them, while small primitives nearer along the ray lie in cells or nodes
// visited later. A traversal that accepts a hit found in the current cell without checking that
// it lies inside that cell (or that stops at the first leaf with a hit) returns the far one.
#include <gtest/gtest.h>

#include "stability_kit.hpp"

namespace cb::test {
namespace {

Scene early_hit_scene() {
  Scene s;
  const uint32_t m = s.add_material(Material{});
  // Quads through the domain [0, 10]^3 at a small angle to the +x rays: each crosses a whole
  // row of cells ahead of where a ray meets it.
  for (int k = 0; k < 3; ++k) {
    const float y0 = 1.0f + 3.5f * float(k), x0 = -1.0f, x1 = 11.0f, dy = 1.6f;
    const Vec3 q[4] = {{x0, y0, -1.0f}, {x1, y0 + dy, -1.0f}, {x1, y0 + dy, 11.0f},
                       {x0, y0, 11.0f}};
    s.add_polygon(q, 4, m, Side::both);
  }
  Sphere big;  // its surface sweeps through the domain like a curved wall
  big.center = Vec3(40.0f, 5.0f, 5.0f);
  big.radius = 33.0f;
  big.material = m;
  big.side = Side::both;
  s.add(big);
  Rng rng(9);
  for (int i = 0; i < 300; ++i) {
    Sphere sp;
    sp.center = Vec3(rng.uniform(0, 10), rng.uniform(0, 10), rng.uniform(0, 10));
    sp.radius = 0.12f;
    sp.material = m;
    s.add(sp);
    Triangle t;
    const Vec3 c(rng.uniform(0, 10), rng.uniform(0, 10), rng.uniform(0, 10));
    for (Vec3& v : t.v) v = c + Vec3(rng.unit_vector()) * 0.2f;
    t.material = m;
    t.side = Side::both;
    s.add(t);
  }
  return s;
}

TEST(EarlyHit, NearerPrimitiveInALaterCellWins) {
  const Scene scene = early_hit_scene();
  Rng rng(11);
  std::vector<Ray> rays(scaled_rays(20000));
  for (std::size_t i = 0; i < rays.size(); ++i) {
    Ray& r = rays[i];
    const bool forward = i % 4 != 3;
    r.org = Vec3(forward ? -2.0f : 12.0f, float(rng.uniform(0, 10)), float(rng.uniform(0, 10)));
    r.dir = Vec3(forward ? 1.0f : -1.0f, float(rng.uniform(-0.08, 0.08)),
                 float(rng.uniform(-0.08, 0.08)));
  }
  const BuiltStrategy brute(scene, {"brute", nlohmann::json::object()});
  std::vector<Hit> expect(rays.size());
  std::vector<RefHit> refs(rays.size());
  for (std::size_t i = 0; i < rays.size(); ++i) {
    brute->intersect(rays[i], expect[i]);
    refs[i] = reference_closest(scene, rays[i]);
  }
  for_each_variant("9 early hit", strategy_variants(), [&](const StrategyVariant& v, Tally& tally,
                                                          std::string& note) {
    note = "closest hit (id, t) vs brute force; error: t vs reference";
    const BuiltStrategy s(scene, v);
    for (std::size_t i = 0; i < rays.size(); ++i) {
      const Ray& r = rays[i];
      ++tally.rays;
      Hit h;
      const Hit& b = expect[i];
      const bool hit = s->intersect(r, h);
      if (hit != b.found() || (hit && h.prim != b.prim)) {
        tally.fail("returned prim " + std::to_string(h.prim) + " instead of " +
                   std::to_string(b.prim) + " " + describe(r));
        continue;
      }
      if (v.exact() && hit && h.t != b.t) tally.fail("t differs from brute " + describe(r));
      if (!hit) continue;
      const RefHit& ref = refs[i];
      if (ref.prim != h.prim) {
        tally.fail("brute and strategy disagree with the reference " + describe(r));
        continue;
      }
      const PrimRef pr = scene.prims[h.prim];
      const double e =
          pr.type == PrimType::sphere
              ? sphere_t_ratio(r, h.t, ref.t, scene.spheres[pr.index].center,
                               scene.spheres[pr.index].radius)
              : triangle_t_ratio(r, h.t, ref);
      tally.error(e);
      if (!(e <= 1.0)) tally.fail("t off the reference " + describe(r));
    }
  });
}

}  // namespace
}  // namespace cb::test
