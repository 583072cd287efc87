// Hard case 4, sphere precision: spheres of radius 1 and 1e-3 at distance/radius 1e4 .. 1e7
// from the ray origin, rays through the disc, just outside it, and tangent within ±1e-6 rad.
// Hit/miss must agree with the double reference (on the float ray's exact values) wherever the
// ray's distance from the centre differs from the radius by more than the kernel's stated
// error band, and t must lie within sphere_t_bound (stability_kit.hpp) of the reference.
// A textbook quadratic (b² - c with c = |o - c|² - r²) fails here from 1e4 on.
#include <gtest/gtest.h>

#include "stability_kit.hpp"

namespace cb::test {
namespace {

struct SphereShot {
  Ray ray;
  bool judged;  // outside the uncertain band: hit/miss must match
  RefHit ref;
};

TEST(SpherePrecision, FarSmallSpheresAndTangentRays) {
  struct Config {
    Scene scene;
    std::vector<SphereShot> shots;
  };
  std::vector<Config> configs;
  const uint64_t per_config = scaled_rays(2000);
  for (double ratio : {1e4, 1e5, 1e6, 1e7})
    for (double radius : {1.0, 1e-3}) {
      Config c;
      Rng rng(uint64_t(ratio) + uint64_t(1e6 * radius));
      const DVec3 org(rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1));
      const DVec3 u = rng.unit_vector();
      const double dist = ratio * radius;
      Sphere sp;
      sp.center = Vec3(DVec3(Vec3(org)) + dist * u);
      sp.radius = float(radius);
      c.scene.add_material(Material{});
      c.scene.add(sp);
      const DVec3 cen(sp.center), o{Vec3(org)};
      const DVec3 w = glm::normalize(cen - o);
      const double D = glm::length(cen - o), tangent = std::asin(double(sp.radius) / D);
      for (uint64_t i = 0; i < per_config; ++i) {
        // Angle off the centre direction: inside, tangent ± 1e-6 rad, or outside.
        double theta;
        switch (i % 3) {
          case 0: theta = tangent * std::sqrt(rng.uniform()); break;
          case 1: theta = tangent + rng.uniform(-1e-6, 1e-6); break;
          default: theta = tangent * rng.uniform(1.0, 3.0);
        }
        const DVec3 p = glm::normalize(glm::cross(w, rng.unit_vector()));
        Ray r;
        r.org = Vec3(o);
        r.dir = Vec3(std::cos(theta) * w + std::sin(theta) * p);
        SphereShot s{r, false, reference_closest(c.scene, r)};
        // The ray's exact distance from the centre, vs the band the float kernel may err by.
        const DVec3 f = DVec3(r.org) - cen, d(r.dir);
        const DVec3 l = f - (glm::dot(f, d) / glm::dot(d, d)) * d;
        const double band = 16.0 * 0x1.0p-24 *
                            (glm::length(DVec3(r.org)) + glm::length(cen) + glm::length(f));
        s.judged = std::fabs(glm::length(l) - radius) > band;
        c.shots.push_back(s);
      }
      configs.push_back(std::move(c));
    }
  for_each_variant("4 sphere precision", strategy_variants(), [&](const StrategyVariant& v,
                                                                 Tally& tally, std::string& note) {
    note = "hit/miss vs reference outside the error band, t within sphere_t_bound; "
           "distance/radius 1e4..1e7, radius 1 and 1e-3, tangent rays within 1e-6 rad";
    for (const Config& c : configs) {
      const BuiltStrategy s(c.scene, v);
      const Sphere& sp = c.scene.spheres[0];
      for (const SphereShot& shot : c.shots) {
        ++tally.rays;
        Hit h;
        const bool hit = s->intersect(shot.ray, h);
        if (shot.judged && hit != shot.ref.found()) {
          tally.fail(std::string(hit ? "false hit " : "false miss ") + describe(shot.ray));
          continue;
        }
        if (hit && !std::isfinite(h.t)) tally.fail("non-finite t " + describe(shot.ray));
        if (hit && shot.ref.found()) {
          const double e = sphere_t_ratio(shot.ray, h.t, shot.ref.t, sp.center, sp.radius);
          tally.error(e);
          if (!(e <= 1.0)) tally.fail("t off the reference " + describe(shot.ray));
        }
      }
    }
  });
}

}  // namespace
}  // namespace cb::test
