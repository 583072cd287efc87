// Hard case 7, refraction: Snell's law at the critical angle ± a few ulps (never NaN, the TIR
// decision agrees with double precision away from the ulps around it), rays entering and
// leaving glass spheres (the refracted ray reaches the far side, the leaving ray does not
// re-hit), and renders of nested dielectrics and a high-index glass cube without lights:
// finite ray trees within the depth bound, and no pixel brighter than the background that
// feeds them (ks + kt <= 1 everywhere: energy never exceeds its input).
#include <gtest/gtest.h>

#include "gen/generators.hpp"
#include "render/spawn.hpp"
#include "render/surface.hpp"
#include "render/whitted.hpp"
#include "render_kit.hpp"

namespace cb::test {
namespace {

TEST(Refraction, CriticalAnglePlusMinusUlps) {
  Tally tally;
  for (float ior : {1.2f, 1.33f, 1.5f, 2.4f}) {
    const Vec3 n(0.0f, 0.0f, 1.0f);
    float s = 1.0f / ior;  // sin of the critical angle, leaving the denser medium
    for (int k = 0; k < 16; ++k) s = std::nextafter(s, 0.0f);
    for (int k = -16; k <= 16; ++k, s = std::nextafter(s, 2.0f)) {
      const Vec3 d(s, 0.0f, -std::sqrt(1.0f - s * s));
      Vec3 out;
      ++tally.rays;
      const bool refracted = refract_dir(d, n, ior, out);
      const double sin2_t = double(ior) * ior * (1.0 - double(-d.z) * -d.z);
      if (refracted && (!is_finite(out) || std::fabs(glm::length(out) - 1.0f) > 1e-5f ||
                        out.z > 0.0f))
        tally.fail("bad refracted direction at ior " + std::to_string(ior));
      if (std::fabs(sin2_t - 1.0) > 1e-5 && refracted != (sin2_t < 1.0))
        tally.fail("TIR decision differs from double at ior " + std::to_string(ior));
    }
  }
  stability_log().add("7 refraction", "refract_dir (critical angle ± 16 ulps)", tally, true,
                      "critical-angle refraction, rays through glass spheres, lightless renders "
                      "whose pixels may not exceed the background (energy)");
  EXPECT_EQ(tally.failures, 0u) << tally.first_failure;
}

Scene nested_glass() {
  Scene s;
  s.background = Vec3(1.0f);
  const uint32_t outer = s.add_material(glass_material(0.85f, 0.15f, 1.5f));
  const uint32_t inner = s.add_material(glass_material(0.7f, 0.3f, 1.33f));
  const uint32_t dense = s.add_material(glass_material(0.95f, 0.05f, 2.4f));
  Material mirror;
  mirror.color = Vec3(0.0f), mirror.kd = 0.0f, mirror.ks = 0.9f;
  const uint32_t m = s.add_material(mirror);
  for (auto [c, r, mat] : {std::tuple{Vec3(0.0f), 1.0f, outer}, {Vec3(0.1f, 0.0f, 0.0f), 0.5f, inner},
                           {Vec3(0.0f, 0.0f, 0.1f), 0.2f, dense}, {Vec3(1.8f, 0.3f, 0.0f), 0.6f, dense}}) {
    Sphere sp;
    sp.center = c, sp.radius = r, sp.material = mat, sp.side = Side::both;
    s.add(sp);
  }
  const Vec3 q[4] = {{-4, -1.5f, -4}, {-4, -1.5f, 4}, {4, -1.5f, 4}, {4, -1.5f, -4}};
  s.add_polygon(q, 4, m, Side::both);
  s.camera.from = Vec3(0.3f, 0.8f, 4.0f), s.camera.at = Vec3(0.2f, 0.0f, 0.0f);
  s.camera.up = Vec3(0, 1, 0), s.camera.fov_deg = 50.0f;
  return s;
}

Scene dense_cube() {
  GeneratorOptions o;
  o.size = 2;
  Scene s = generate("cube-mesh", o);
  s.lights.clear();
  s.ambient = Vec3(0.0f);
  s.background = Vec3(1.0f);
  s.materials[0] = glass_material(0.9f, 0.1f, 2.4f);
  return s;
}

TEST(Refraction, RaysThroughGlassSpheresAndLightlessRenders) {
  const Scene nested = nested_glass(), cube = dense_cube();
  for_each_variant("7 refraction", strategy_variants(), [&](const StrategyVariant& v,
                                                           Tally& tally, std::string&) {
    // Rays entering the outer sphere from outside must leave it at its far side, and the ray
    // that leaves may not hit the sphere again (scene: the outer sphere alone).
    Scene alone;
    alone.add_material(glass_material(0.85f, 0.15f, 1.5f));
    alone.spheres.reserve(1);
    alone.add(nested.spheres[0]);
    alone.spheres[0].material = 0;
    const BuiltStrategy one(alone, v);
    const SurfaceGeometry surf(alone);
    Rng rng(7);
    for (int i = 0; i < 4000; ++i) {
      Ray eye;
      eye.org = Vec3(4.0 * rng.unit_vector());
      eye.dir = Vec3(glm::normalize(0.999 * rng.unit_vector() - DVec3(eye.org) / 4.0));
      Hit h;
      if (!one->intersect(eye, h)) continue;
      ++tally.rays;
      const SurfacePoint p = surf.at(eye, h);
      Vec3 in;
      if (!refract_dir(eye.dir, p.ns, 1.0f / 1.5f, in)) {
        tally.fail("TIR entering a sphere " + describe(eye));
        continue;
      }
      const Ray r1 = spawn_ray(p, in);
      Hit h1;
      if (!one->intersect(r1, h1) || h1.t < 1e-3f) {
        tally.fail("refracted ray did not reach the far side " + describe(r1));
        continue;
      }
      const SurfacePoint q = surf.at(r1, h1);
      Vec3 out;
      const Vec3 leave = refract_dir(r1.dir, q.ns, 1.5f, out) ? out : reflect_dir(r1.dir, q.ns);
      const Ray r2 = spawn_ray(q, leave);
      Hit h2;
      const bool inside = glm::dot(leave, q.ng) < 0.0f;  // TIR keeps it inside
      if (one->intersect(r2, h2) != inside)
        tally.fail(std::string(inside ? "reflected ray escaped " : "leaving ray re-hit ") +
                   describe(r2));
    }
    // Lightless renders: ray trees bounded by depth, pixels never above the background.
    for (const auto& [scene, name] : {std::pair{&nested, "nested dielectrics"},
                                      std::pair{&cube, "ior 2.4 cube"}}) {
      const BuiltStrategy s(*scene, v);
      RenderSettings rs;
      rs.width = rs.height = 16;
      rs.max_depth = 7;
      rs.count = false;
      rs.progress = false;
      const RenderResult r = render(*scene, *s.strategy, rs);
      scan_render(r, 1.0 + 1e-5, tally, name);
      const uint64_t eye = r.counters[Counter::eye];
      const uint64_t tree = r.counters[Counter::reflection] + r.counters[Counter::refraction];
      if (eye != 256u || tree > eye * ((1u << rs.max_depth) - 2) || r.counters[Counter::shadow])
        tally.fail(std::string(name) + ": ray tree beyond its depth bound");
    }
  });
}

}  // namespace
}  // namespace cb::test
