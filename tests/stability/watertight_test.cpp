// Hard case 1, watertightness: closed meshes (icosphere, cube mesh, a teapot-like pot body,
// and an icosphere far from the origin) shot from inside — random directions and rays aimed
// exactly at vertices and at points on edges. Every ray must hit (no escapes), and sampled
// hits must match the double-precision reference.
#include <gtest/gtest.h>

#include "gen/generators.hpp"
#include "stability_kit.hpp"

namespace cb::test {
namespace {

struct ClosedMesh {
  std::string name;
  Scene scene;
  DVec3 inside_lo, inside_hi;  // a box of interior points the rays start from
};

// A teapot-like pot body of revolution (flat bottom, bulge, shoulder, lid dome), closed at
// both poles;
// every vertex is computed once, so neighbours share bit-identical vertices.
Scene teapot_body(int segments) {
  // Convex in profile: from inside, a ray aimed at a vertex then crosses the surface there
  // (in a concave region it could touch a vertex and go on inside, which rounding decides).
  static const double profile[][2] = {  // (radius, height), bottom pole to top pole
      {0.0, 0.0},  {0.55, 0.0}, {0.75, 0.1},  {0.88, 0.3},  {0.92, 0.5},
      {0.86, 0.72}, {0.7, 0.88}, {0.45, 0.98}, {0.2, 1.03}, {0.0, 1.05}};
  const int rings = int(std::size(profile));
  Scene s;
  const uint32_t m = s.add_material(Material{});
  std::vector<Vec3> v;  // ring-major; poles repeated per segment but bit-identical
  for (int i = 0; i < rings; ++i)
    for (int k = 0; k < segments; ++k) {
      const double a = 2.0 * M_PI * k / segments;
      v.emplace_back(float(profile[i][0] * std::cos(a)), float(profile[i][1]),
                     float(profile[i][0] * std::sin(a)));
    }
  auto at = [&](int i, int k) { return v[std::size_t(i) * segments + (k % segments)]; };
  auto tri = [&](Vec3 a, Vec3 b, Vec3 c) {
    Triangle t;
    t.v[0] = a, t.v[1] = b, t.v[2] = c;
    t.material = m;
    t.side = Side::both;
    s.add(t);
  };
  for (int i = 0; i + 1 < rings; ++i)
    for (int k = 0; k < segments; ++k) {
      const Vec3 a = at(i, k), b = at(i, k + 1), c = at(i + 1, k + 1), d = at(i + 1, k);
      if (i > 0) tri(a, b, c);               // no sliver at the bottom pole
      if (i + 2 < rings) tri(a, c, d);        // nor at the top pole
    }
  return s;
}

Scene shifted(Scene s, Vec3 offset) {
  for (Triangle& t : s.triangles)
    for (Vec3& p : t.v) p += offset;
  return s;
}

std::vector<ClosedMesh> closed_meshes() {
  GeneratorOptions ico;
  ico.size = 3;
  GeneratorOptions cube;
  cube.size = 8;
  std::vector<ClosedMesh> out;
  out.push_back({"icosphere 3", generate("icosphere", ico), DVec3(-0.5), DVec3(0.5)});
  out.push_back({"cube-mesh 8", generate("cube-mesh", cube), DVec3(-0.9), DVec3(0.9)});
  out.push_back({"pot body", teapot_body(48), DVec3(-0.4, 0.15, -0.4), DVec3(0.4, 0.85, 0.4)});
  const Vec3 far(1000.0f, -2000.0f, 500.0f);
  out.push_back({"icosphere 3 at 2e3", shifted(generate("icosphere", ico), far),
                 DVec3(far) - 0.5, DVec3(far) + 0.5});
  return out;
}

// Rays from inside: a third random, a third exactly at a vertex, a third at a point on an edge.
Ray inside_ray(const ClosedMesh& m, Rng& rng, uint64_t i) {
  Ray r;
  r.org = Vec3(m.inside_lo + (m.inside_hi - m.inside_lo) *
                                 DVec3(rng.uniform(), rng.uniform(), rng.uniform()));
  const Triangle& t = m.scene.triangles[rng.below(uint32_t(m.scene.triangles.size()))];
  const int k = int(rng.below(3));
  switch (i % 3) {
    case 0: r.dir = Vec3(rng.unit_vector()); break;
    case 1: r.dir = t.v[k] - r.org; break;
    default: {
      const float s = float(rng.uniform());
      r.dir = (t.v[k] + s * (t.v[(k + 1) % 3] - t.v[k])) - r.org;
    }
  }
  return r;
}

TEST(Watertight, NoRayEscapesAClosedMesh) {
  const auto meshes = closed_meshes();
  const auto variants = strategy_variants();
  // >= 10^6 rays across the suite: per mesh and variant, 10^6 / (meshes · exact variants).
  std::size_t exact = 0;
  for (const auto& v : variants) exact += v.exact();
  const uint64_t per_cell = scaled_rays(1000000) / (meshes.size() * exact) + 1;
  // The same rays for every variant; the reference on every 16th, computed once.
  struct Shot {
    Ray ray;
    RefHit ref;
  };
  std::vector<std::vector<Shot>> shots(meshes.size());
  for (std::size_t m = 0; m < meshes.size(); ++m) {
    Rng rng(17 + m);
    for (uint64_t i = 0; i < per_cell; ++i) {
      Shot s{inside_ray(meshes[m], rng, i), {}};
      if (i % 16 == 0) s.ref = reference_closest(meshes[m].scene, s.ray);
      shots[m].push_back(s);
    }
  }
  for_each_variant("1 watertight", variants, [&](const StrategyVariant& v, Tally& tally,
                                                 std::string& note) {
    note = "escapes (miss or not occluded); error: t vs reference on every 16th ray";
    for (std::size_t m = 0; m < meshes.size(); ++m) {
      const BuiltStrategy s(meshes[m].scene, v);
      const std::string& name = meshes[m].name;
      for (std::size_t i = 0; i < shots[m].size(); ++i) {
        const Ray& r = shots[m][i].ray;
        ++tally.rays;
        Hit h;
        const bool hit = s->intersect(r, h);
        if (!hit || !s->occluded(r)) {
          tally.fail(name + ": escaped " + describe(r));
          continue;
        }
        if (i % 16 == 0) {
          const RefHit& ref = shots[m][i].ref;
          const double e = ref.found() ? triangle_t_ratio(r, h.t, ref) : INFINITY;
          tally.error(e);
          if (!(e <= 1.0)) tally.fail(name + ": t off the reference " + describe(r) + versus(h, ref));
        }
      }
    }
  });
}

}  // namespace
}  // namespace cb::test
