// Hard case 3, self-intersection: secondary rays spawned with the renderer's spawn_ray /
// spawn_ray_to must never re-hit the surface they leave (acne). Scenes of convex objects (a
// floor polygon, a sphere, an icosphere mesh) translated to 1e4..1e6 and scaled 1e-3..1e3:
// reflection and shadow rays leaving an object outward may not hit it again; rays continuing
// inward through a closed object must reach its far side (reference distance), not re-hit near.
#include <gtest/gtest.h>

#include "gen/generator_kit.hpp"
#include "render/spawn.hpp"
#include "render/surface.hpp"
#include "render/whitted.hpp"
#include "stability_kit.hpp"

namespace cb::test {
namespace {

struct AcneScene {
  Scene scene;
  uint32_t sphere, first_mesh;  // ids: 0 floor, sphere, then the icosphere mesh
  Vec3 light;
};

// Object of primitive id: 0 floor, 1 sphere, 2 mesh.
int object_of(const AcneScene& a, uint32_t id) {
  return id == 0 ? 0 : id == a.sphere ? 1 : 2;
}

AcneScene acne_scene(double translate, double scale) {
  AcneScene a;
  Scene& s = a.scene;
  const uint32_t m = s.add_material(Material{});
  const DVec3 t = translate * DVec3(1.0, 0.5, -0.75);
  auto place = [&](DVec3 p) { return Vec3(t + scale * p); };
  const Vec3 floor[4] = {place({-4, -1, -4}), place({-4, -1, 4}), place({4, -1, 4}),
                         place({4, -1, -4})};
  s.add_polygon(floor, 4, m, Side::both);
  Sphere sp;
  sp.center = place({0, 0, 0});
  sp.radius = float(scale);
  sp.material = m;
  sp.side = Side::both;
  a.sphere = s.add(sp);
  a.first_mesh = uint32_t(s.prims.size());
  gen::add_icosphere(s, place({2.5, 0, 0}), float(scale), 2, false, m);
  for (Triangle& tr : s.triangles) tr.side = Side::both;
  a.light = place({3, 8, 2});
  return a;
}

// Run for the combinations where the objects are at least 16 ulps of the translation across
// (smaller ones cannot be represented in float at all: the floor collapses to zero area).
bool representable(double translate, double scale) {
  return translate == 0.0 || scale >= 16.0 * std::ldexp(1.0, std::ilogb(translate) - 23);
}

TEST(SelfIntersection, SpawnedRaysNeverReHitTheirSurface) {
  const auto variants = strategy_variants();
  const uint64_t eye_rays = scaled_rays(1500);
  for_each_variant("3 self-intersection", variants, [&](const StrategyVariant& v, Tally& tally,
                                                        std::string& note) {
    note = "acne: secondary rays (reflection, shadow, inward) re-hitting their own object; "
           "translations 0, 1e4, 1e5, 1e6 x scales 1e-3, 1, 1e3 where representable; error: "
           "inward t vs reference";
    for (double translate : {0.0, 1e4, 1e5, 1e6})
      for (double scale : {1e-3, 1.0, 1e3}) {
        if (!representable(translate, scale)) continue;
        const AcneScene a = acne_scene(translate, scale);
        const BuiltStrategy s(a.scene, v);
        const SurfaceGeometry surfaces(a.scene);
        const std::string where =
            "translate " + std::to_string(translate) + " scale " + std::to_string(scale) + ": ";
        Rng rng(5);
        const DVec3 c = DVec3(a.scene.spheres[0].center);
        for (uint64_t i = 0; i < eye_rays; ++i) {
          // Eye rays from above the floor toward the objects.
          DVec3 from = rng.unit_vector();
          from.y = std::fabs(from.y);
          Ray eye;
          eye.org = Vec3(c + scale * (DVec3(1.25, 0, 0) + 7.0 * from));
          const DVec3 target(rng.uniform(-1.5, 4.0), rng.uniform(-1.0, 1.2), rng.uniform(-1.5, 1.5));
          eye.dir = Vec3(glm::normalize(c + scale * target - DVec3(eye.org)));
          Hit h;
          if (!s->intersect(eye, h)) continue;
          const SurfacePoint p = surfaces.at(eye, h);
          const int obj = object_of(a, h.prim);
          auto rehit = [&](const Ray& r, const char* what) {
            ++tally.rays;
            Hit h2;
            if (s->intersect(r, h2) && object_of(a, h2.prim) == obj)
              tally.fail(where + what + " acne " + describe(r));
          };
          rehit(spawn_ray(p, reflect_dir(eye.dir, p.nf)), "reflection");
          if (glm::dot(p.nf, a.light - p.p) > 0.0f) {
            ++tally.rays;
            if (s->occluded(spawn_ray_to(p, a.light))) {
              // Blocked is fine when another object is in the way; never by its own surface.
              Ray sr = spawn_ray_to(p, a.light);
              Hit h2;
              if (s->intersect(sr, h2) && object_of(a, h2.prim) == obj)
                tally.fail(where + "shadow acne " + describe(sr));
            }
          }
          if (obj == 0) continue;
          // Straight on into the closed object: the next hit is its far side.
          const Ray in = spawn_ray(p, eye.dir);
          ++tally.rays;
          Hit h3;
          const RefHit ref = reference_closest(a.scene, in);
          if (!s->intersect(in, h3) || !ref.found()) {
            tally.fail(where + "inward ray missed " + describe(in));
            continue;
          }
          const double e = obj == 1 ? sphere_t_ratio(in, h3.t, ref.t, a.scene.spheres[0].center,
                                                     a.scene.spheres[0].radius)
                                    : triangle_t_ratio(in, h3.t, ref);
          tally.error(e);
          if (object_of(a, h3.prim) != obj || !(e <= 1.0))
            tally.fail(where + "inward ray stopped short " + describe(in));
        }
      }
  });
}

}  // namespace
}  // namespace cb::test
