// `terrain`: a fractal height field over [-1,1]^2 — fBm of value noise (hashed lattice values,
// smoothstep interpolation, an octave per doubling of frequency down to the grid spacing) —
// as an n x n grid of 2n² triangles (optionally patches with vertex normals), with a reflective
// water plane. The large-triangle-count benchmark scene; vertices are shared bit for bit.
#include <cmath>
#include <vector>

#include "gen/generator_kit.hpp"
#include "gen/random.hpp"

namespace cb::gen {

namespace {

constexpr double kWaterLevel = -0.05;

// Value noise of one octave: the lattice has `cells` cells across [-1, 1].
double value_noise(uint64_t seed, int octave, double cells, double x, double y) {
  const double gx = (x + 1.0) * 0.5 * cells, gy = (y + 1.0) * 0.5 * cells;
  const double fx0 = std::floor(gx), fy0 = std::floor(gy);
  const uint64_t ix = uint64_t(fx0), iy = uint64_t(fy0);
  const double fx = gx - fx0, fy = gy - fy0;
  const double sx = fx * fx * (3.0 - 2.0 * fx), sy = fy * fy * (3.0 - 2.0 * fy);
  auto at = [&](uint64_t i, uint64_t j) {
    return hash_uniform(seed, uint64_t(octave), i << 32 | j);
  };
  const double a = at(ix, iy), b = at(ix + 1, iy), c = at(ix, iy + 1), d = at(ix + 1, iy + 1);
  return (a + (b - a) * sx) + ((c + (d - c) * sx) - (a + (b - a) * sx)) * sy;
}

double height(uint64_t seed, int n, double x, double y) {
  double h = 0.0, amplitude = 0.35, cells = 2.0;
  for (int octave = 0; cells <= 2.0 * n && octave < 24; ++octave) {
    h += amplitude * (2.0 * value_noise(seed, octave, cells, x, y) - 1.0);
    amplitude *= 0.5;
    cells *= 2.0;
  }
  return h;
}

}  // namespace

Scene make_terrain(const GeneratorOptions& o) {
  const std::size_t target = integer_size(o, "terrain", "approximate triangles", 2, 20'000'000);
  const int n = std::max(1, int(std::sqrt(double(target) / 2.0) + 0.5));
  const bool patches = o.primitive == "patch";
  Scene s;
  s.name = scene_name("terrain", o, "triangle", true);
  s.background = kSpdBackground;
  s.camera = camera_looking_at(Vec3(-1.6f, -2.4f, 1.5f), Box3{Vec3(-1, -1, 0), Vec3(1, 1, 0)});
  set_lights(s, {Vec3(-100, -100, 100), Vec3(3, -2, 4)});
  const uint32_t rock = s.add_material(nff_material(Vec3(0.5f, 0.45f, 0.35f), 0.9f, 0, 1, 0, 1));
  const uint32_t water =
      s.add_material(nff_material(Vec3(0.2f, 0.35f, 0.6f), 0.3f, 0.6f, 60.0f, 0, 1));
  s.materials[rock].name = "rock";
  s.materials[water].name = "water";

  const int m = n + 1;  // vertices per row
  std::vector<double> h(std::size_t(m) * m);
  std::vector<Vec3> points(h.size()), normals(patches ? h.size() : 0);
  auto coord = [&](int i) { return 2.0 * double(i) / double(n) - 1.0; };
  for (int j = 0; j < m; ++j)
    for (int i = 0; i < m; ++i) {
      h[std::size_t(j) * m + i] = height(o.seed, n, coord(i), coord(j));
      points[std::size_t(j) * m + i] = Vec3(coord(i), coord(j), h[std::size_t(j) * m + i]);
    }
  if (patches)
    for (int j = 0; j < m; ++j)
      for (int i = 0; i < m; ++i) {
        // Central differences (one-sided at the border) of the height over the grid.
        const int i0 = std::max(i - 1, 0), i1 = std::min(i + 1, n);
        const int j0 = std::max(j - 1, 0), j1 = std::min(j + 1, n);
        const double dx =
            (h[std::size_t(j) * m + i1] - h[std::size_t(j) * m + i0]) / (coord(i1) - coord(i0));
        const double dy =
            (h[std::size_t(j1) * m + i] - h[std::size_t(j0) * m + i]) / (coord(j1) - coord(j0));
        normals[std::size_t(j) * m + i] = Vec3(glm::normalize(DVec3(-dx, -dy, 1.0)));
      }

  const std::size_t count = 2 * std::size_t(n) * n;
  s.triangles.reserve(count);
  s.prims.reserve(count + 1);
  auto triangle = [&](std::size_t a, std::size_t b, std::size_t c) {
    Triangle t;
    const std::size_t idx[3] = {a, b, c};
    for (int k = 0; k < 3; ++k) {
      t.v[k] = points[idx[k]];
      if (patches) t.n[k] = normals[idx[k]];
    }
    t.has_normals = patches;
    t.material = rock;
    // Patches are two-sided, as the NFF reader makes every `pp`, so that writing the scene as
    // NFF and reading it back keeps its sidedness.
    t.side = patches ? Side::both : Side::front;
    s.add(t);
  };
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const std::size_t a = std::size_t(j) * m + i, b = a + 1, c = a + m + 1, d = a + m;
      triangle(a, b, c);  // counter-clockwise seen from above
      triangle(a, c, d);
    }
  const float w = float(kWaterLevel);
  add_quad(s, Vec3(1, 1, w), Vec3(-1, 1, w), Vec3(-1, -1, w), Vec3(1, -1, w), water);
  return s;
}

}  // namespace cb::gen
