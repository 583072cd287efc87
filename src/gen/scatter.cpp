// Random primitives for `uniform` and `clustered` (see scatter.hpp).
#include "gen/scatter.hpp"

#include <cmath>

namespace cb::gen {

namespace {

// A point of the unit ball by rejection from the cube: arithmetic only.
DVec3 in_unit_ball(SplitMix64& rng) {
  for (;;) {
    const DVec3 p(rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1));
    if (glm::dot(p, p) <= 1.0) return p;
  }
}

}  // namespace

double portable_cbrt(double a) {
  double x = a > 1.0 ? a : 1.0;  // above the root, so Newton descends monotonically
  for (int i = 0; i < 200; ++i) x = (2.0 * x + a / (x * x)) / 3.0;
  return x;
}

double scatter_radius(std::size_t n) {
  return portable_cbrt(0.8 * 3.0 / (4.0 * 3.14159265358979323846 * double(n)));
}

Scatter::Scatter(const char* name, const GeneratorOptions& o, std::size_t n)
    : kind(o.primitive == "triangle" ? ScatterKind::triangle : ScatterKind::sphere) {
  scene.name = scene_name(name, o, "sphere", true);
  scene.background = kSpdBackground;
  const Box3 box{Vec3(-1.0f), Vec3(1.0f)};
  scene.camera = camera_framing(box, Vec3(2.1f, 1.3f, 1.7f));
  set_lights(scene, {Vec3(6, 4.5f, 3), Vec3(1.5f, -6, 6), Vec3(-4.5f, 1.5f, 7.5f)});
  const Material mats[4] = {
      nff_material(Vec3(0.9f, 0.25f, 0.2f), 0.8f, 0.0f, 1.0f, 0, 1),
      nff_material(Vec3(0.25f, 0.5f, 0.9f), 0.6f, 0.3f, 20.0f, 0, 1),
      nff_material(Vec3(0.9f), 0.2f, 0.8f, 50.0f, 0, 1),
      nff_material(Vec3(1.0f), 0.05f, 0.1f, 100.0f, 0.85f, 1.5f),
  };
  const char* names[4] = {"matte", "plastic", "mirror", "glass"};
  for (int i = 0; i < 4; ++i) {
    palette[i] = scene.add_material(mats[i]);
    scene.materials[palette[i]].name = names[i];
  }
  scene.prims.reserve(n);
  (kind == ScatterKind::sphere ? scene.spheres.reserve(n) : scene.triangles.reserve(n));
}

void Scatter::add(SplitMix64& rng, DVec3 center, double size) {
  // 40% matte, 30% plastic, 20% mirror, 10% glass.
  const uint32_t pick = rng.below(10);
  const uint32_t material = palette[pick < 4 ? 0 : pick < 7 ? 1 : pick < 9 ? 2 : 3];
  const Side side = side_for(scene.materials[material]);
  if (kind == ScatterKind::sphere) {
    scene.add(Sphere{Vec3(center), float(size), material, side});
    return;
  }
  Triangle t;
  t.material = material;
  t.side = side;
  for (;;) {
    for (Vec3& v : t.v) v = Vec3(center + size * in_unit_ball(rng));
    // Resample slivers: area at least 2% of the largest possible (3√3/4 size²).
    const Vec3 n = glm::cross(t.v[1] - t.v[0], t.v[2] - t.v[0]);
    if (0.5 * glm::length(DVec3(n)) >= 0.02 * 1.299 * size * size) break;
  }
  scene.add(t);
}

}  // namespace cb::gen
