// SPD's tetra: a Sierpinski tetrahedral pyramid. A tetrahedron is replaced by the four
// half-size ones at its corners, `size - 1` times, and the last level emits four faces each;
// reproduces SPD's tetra-sN.nff face for face (order, winding, vertex values).
#include "gen/generator_kit.hpp"

namespace cb::gen {

namespace {

struct Tetra {
  Scene& scene;
  uint32_t material;
  bool triangles;  // Triangle primitives instead of 3-vertex polygons (NFF `p 3`)

  void face(Vec3 a, Vec3 b, Vec3 c) {
    if (!triangles) {
      const Vec3 v[3] = {a, b, c};
      scene.add_polygon(v, 3, material, Side::front);
      return;
    }
    Triangle t;
    t.v[0] = a;
    t.v[1] = b;
    t.v[2] = c;
    t.material = material;
    scene.add(t);
  }

  // Corners are dyadic fractions, so the midpoints are exact in float at every allowed level.
  void build(const Vec3 (&v)[4], int level) {
    if (level == 0) {
      // Outward winding (counter-clockwise seen from outside) in SPD's face order.
      face(v[0], v[1], v[2]);
      face(v[3], v[2], v[1]);
      face(v[2], v[3], v[0]);
      face(v[1], v[0], v[3]);
      return;
    }
    for (int i = 0; i < 4; ++i) {
      Vec3 corner[4];
      for (int j = 0; j < 4; ++j) corner[j] = (v[i] + v[j]) * 0.5f;
      build(corner, level - 1);
    }
  }
};

}  // namespace

Scene make_tetra(const GeneratorOptions& o) {
  const int level = int(integer_size(o, "tetra", "recursion level", 1, 10));
  Scene s;
  s.name = scene_name("tetra", o, "polygon", false);
  s.background = kSpdBackground;
  // SPD's view of the pyramid, as its files print it (up is oblique: along (-1, -1, 1)).
  s.camera.from = Vec3(1.02285f, -3.17715f, -2.17451f);
  s.camera.at = Vec3(-0.004103f, -0.004103f, 0.216539f);
  s.camera.up = Vec3(-0.816497f, -0.816497f, 0.816497f);
  s.camera.fov_deg = 45.0f;
  s.camera.hither = 1.0f;
  set_lights(s, {Vec3(2, -18, -5)});
  const uint32_t red =
      s.add_material(nff_material(Vec3(1.0f, 0.2f, 0.2f), 1.0f, 0, 100000.0f, 0, 0));
  s.materials[red].name = "tetra";
  const std::size_t faces = std::size_t(1) << (2 * level);
  s.prims.reserve(faces);
  Tetra t{s, red, o.primitive == "triangle"};
  const Vec3 corners[4] = {Vec3(-1, -1, 1), Vec3(-1, 1, -1), Vec3(1, -1, -1), Vec3(1, 1, 1)};
  t.build(corners, level - 1);
  return s;
}

}  // namespace cb::gen
