// SPD's sphereflake ("balls"): a sphere with nine children of one third its radius touching it —
// three tilted up at 54.7° (the cube-diagonal elevation) and six around the equator — and so on
// recursively, above a 24x24 ground quad. Reproduces SPD's balls-sN.nff in order and geometry.
#include <cmath>

#include "gen/generator_kit.hpp"

namespace cb::gen {

namespace {

using DMat3 = glm::dmat3;

// The nine child directions in the parent's frame: three groups 120° apart, each a raised child
// at azimuth 45°+120°g followed by equatorial ones at 15°+120°g and 75°+120°g. Built from square
// roots only (exact IEEE operations), so every platform gets the same bits.
struct ChildDirections {
  DVec3 dir[9];
  ChildDirections() {
    const double r2 = std::sqrt(2.0), r3 = std::sqrt(3.0), r6 = std::sqrt(6.0);
    const double c15 = (r6 + r2) / 4.0, s15 = (r6 - r2) / 4.0, c45 = r2 / 2.0;
    // Rotating (c, s) by 120°: cos 120° = -1/2, sin 120° = √3/2.
    auto turn = [&](glm::dvec2 v) {
      return glm::dvec2(-0.5 * v.x - 0.5 * r3 * v.y, 0.5 * r3 * v.x - 0.5 * v.y);
    };
    glm::dvec2 up(c45, c45), eq_a(c15, s15), eq_b(s15, c15);
    const double rise_h = 1.0 / r3, rise_z = std::sqrt(2.0 / 3.0);
    for (int g = 0; g < 3; ++g) {
      dir[3 * g + 0] = DVec3(up * rise_h, rise_z);
      dir[3 * g + 1] = DVec3(eq_a, 0.0);
      dir[3 * g + 2] = DVec3(eq_b, 0.0);
      up = turn(up);
      eq_a = turn(eq_a);
      eq_b = turn(eq_b);
    }
  }
};

// A child's frame is the shortest rotation taking +z to its direction from the parent (found
// by fitting frames to SPD's output). Straight down, where that rotation's axis is undefined,
// SPD uses the half turn about y.
DMat3 frame_for(DVec3 a) {
  const double s = std::sqrt(a.x * a.x + a.y * a.y), c = a.z;
  if (s < 1e-9)
    return c > 0.0 ? DMat3(1.0) : DMat3(DVec3(-1, 0, 0), DVec3(0, 1, 0), DVec3(0, 0, -1));
  const double kx = -a.y / s, ky = a.x / s, t = 1.0 - c;
  // Rodrigues about k = (kx, ky, 0); glm matrices are column-major.
  return DMat3(DVec3(c + t * kx * kx, t * kx * ky, -s * ky),
               DVec3(t * kx * ky, c + t * ky * ky, s * kx), DVec3(s * ky, -s * kx, c));
}

void flake(Scene& scene, const ChildDirections& dirs, DVec3 center, double radius,
           const DMat3& frame, int level, uint32_t material) {
  scene.add(Sphere{Vec3(center), float(radius), material, Side::front});
  if (level == 0) return;
  const double child_radius = radius / 3.0;
  for (const DVec3& d : dirs.dir) {
    const DVec3 a = frame * d;
    flake(scene, dirs, center + (radius + child_radius) * a, child_radius, frame_for(a), level - 1,
          material);
  }
}

}  // namespace

void add_sphereflake(Scene& scene, DVec3 center, double radius, int level, uint32_t material) {
  flake(scene, ChildDirections(), center, radius, DMat3(1.0), level, material);
}

Scene make_balls(const GeneratorOptions& o) {
  const int level = int(integer_size(o, "balls", "recursion level", 1, 7));
  Scene s;
  s.name = scene_name("balls", o, "sphere", false);
  s.background = kSpdBackground;
  s.camera.from = Vec3(2.1f, 1.3f, 1.7f);
  s.camera.at = Vec3(0.0f);
  s.camera.up = Vec3(0.0f, 0.0f, 1.0f);
  s.camera.fov_deg = 45.0f;
  s.camera.hither = 0.01f;
  set_lights(s, {Vec3(4, 3, 2), Vec3(1, -4, 4), Vec3(-3, 1, 5)});
  const uint32_t floor =
      s.add_material(nff_material(Vec3(1.0f, 0.75f, 0.33f), 0.8f, 0.0f, 100000.0f, 0, 1));
  // Shine 3.0827: SPD's exponent for a 37° highlight half-angle, as its files print it.
  const uint32_t balls =
      s.add_material(nff_material(Vec3(1.0f, 0.9f, 0.7f), 0.5f, 0.5f, 3.0827f, 0, 1));
  s.materials[floor].name = "floor";
  s.materials[balls].name = "flake";
  add_quad(s, Vec3(12, 12, -0.5f), Vec3(-12, 12, -0.5f), Vec3(-12, -12, -0.5f),
           Vec3(12, -12, -0.5f), floor);
  std::size_t count = 0;
  for (std::size_t k = 0, p = 1; k <= std::size_t(level); ++k, p *= 9) count += p;
  s.spheres.reserve(count);
  s.prims.reserve(count + 1);
  add_sphereflake(s, DVec3(0.0), 0.5, level, balls);
  return s;
}

}  // namespace cb::gen
