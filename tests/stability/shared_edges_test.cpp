// Hard case 2, shared edges: rays aimed exactly at points of edges shared by adjacent
// triangles (a jittered triangulated sheet), adjacent polygons (a sheet of planar quads), the
// triangulation diagonals inside polygons, and the radial edges of large many-sided polygons
// (which use a per-polygon BVH) must hit one of the neighbours, from either side.
#include <gtest/gtest.h>

#include <bit>
#include <map>

#include "stability_kit.hpp"

namespace cb::test {
namespace {

struct Sheet {
  std::string name;
  Scene scene;
  std::vector<std::pair<Vec3, Vec3>> inner_edges;  // shared by two faces (or inside one polygon)
  std::vector<Vec3> inner_vertices;  // not on the sheet's boundary (aiming at a boundary
                                     // vertex, rounding decides hit or miss)
};

using Key = std::pair<uint64_t, uint64_t>;
uint64_t bits2(Vec3 v) {  // x, y only: the sheets are indexed by their (x, y) grid position
  return uint64_t(std::bit_cast<uint32_t>(v.x)) << 32 | std::bit_cast<uint32_t>(v.y);
}

// Edges that two faces share, found by their endpoints' bits.
void collect_shared(const std::vector<std::vector<Vec3>>& faces, Sheet& out) {
  std::map<Key, int> uses;
  std::map<Key, std::pair<Vec3, Vec3>> ends;
  for (const auto& f : faces)
    for (std::size_t k = 0; k < f.size(); ++k) {
      Vec3 a = f[k], b = f[(k + 1) % f.size()];
      Key key{bits2(a), bits2(b)};
      if (key.first > key.second) std::swap(key.first, key.second);
      ++uses[key];
      ends[key] = {a, b};
    }
  for (const auto& [key, n] : uses)
    if (n == 2) out.inner_edges.push_back(ends[key]);
}

// An n x n grid in the unit square of the xy plane, interior points jittered; `bump` lifts
// them out of the plane. Both sheets stay planar: at a fold a ray can touch an edge without
// crossing, and rounding then legitimately decides hit or miss. Then rotated.
std::vector<Vec3> grid_points(int n, bool bump, Rng& rng) {
  std::vector<Vec3> p;
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) {
      const bool inner = i > 0 && j > 0 && i < n && j < n;
      const double jx = inner ? rng.uniform(-0.3, 0.3) / n : 0.0;
      const double jy = inner ? rng.uniform(-0.3, 0.3) / n : 0.0;
      const double z = bump ? 0.05 * std::sin(7.0 * i / n) * std::cos(5.0 * j / n) : 0.0;
      p.emplace_back(float(double(i) / n + jx), float(double(j) / n + jy), float(z));
    }
  return p;
}

// Edges are keyed by (x, y) bits before rotation; rotating afterwards keeps bits consistent
// because each vertex is rotated once and stored once.
const DVec3 kSheetNormal(0.48, 0.64, 0.6);  // the rotation's image of +z

Vec3 rotate(Vec3 p) {
  const glm::dmat3 r = glm::dmat3(0.36, 0.48, -0.8, -0.8, 0.6, 0.0, 0.48, 0.64, 0.6);
  return Vec3(r * (DVec3(p) - DVec3(0.5, 0.5, 0.0)));
}

Sheet triangle_sheet() {
  Sheet s{"triangles", {}, {}, {}};
  const uint32_t m = s.scene.add_material(Material{});
  Rng rng(2);
  const int n = 24;
  const auto p = grid_points(n, false, rng);
  std::vector<std::vector<Vec3>> faces;
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const Vec3 a = p[j * (n + 1) + i], b = p[j * (n + 1) + i + 1],
                 c = p[(j + 1) * (n + 1) + i + 1], d = p[(j + 1) * (n + 1) + i];
      faces.push_back({a, b, c});
      faces.push_back({a, c, d});
    }
  collect_shared(faces, s);
  for (const auto& f : faces) {
    Triangle t;
    for (int k = 0; k < 3; ++k) t.v[k] = rotate(f[k]);
    t.material = m;
    t.side = Side::both;
    s.scene.add(t);
  }
  for (auto& [a, b] : s.inner_edges) a = rotate(a), b = rotate(b);
  for (int j = 1; j < n; ++j)
    for (int i = 1; i < n; ++i) s.inner_vertices.push_back(rotate(p[j * (n + 1) + i]));
  return s;
}

Sheet polygon_sheet() {
  Sheet s{"polygons", {}, {}, {}};
  const uint32_t m = s.scene.add_material(Material{});
  Rng rng(4);
  const int n = 16;
  const auto p = grid_points(n, false, rng);
  std::vector<std::vector<Vec3>> faces;
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i)
      faces.push_back({p[j * (n + 1) + i], p[j * (n + 1) + i + 1], p[(j + 1) * (n + 1) + i + 1],
                       p[(j + 1) * (n + 1) + i]});
  // A disc of 6 sectors with 40 arc vertices each beside the quads: large polygons, with a
  // per-polygon BVH, sharing radial edges.
  const int sectors = 6, arc = 40;
  const Vec3 centre(1.6f, 0.5f, 0.0f);
  std::vector<Vec3> rim;
  for (int k = 0; k < sectors * arc; ++k) {
    const double a = 2.0 * M_PI * k / (sectors * arc);
    rim.emplace_back(float(1.6 + 0.45 * std::cos(a)), float(0.5 + 0.45 * std::sin(a)), 0.0f);
  }
  for (int q = 0; q < sectors; ++q) {
    std::vector<Vec3> f{centre};
    for (int k = 0; k <= arc; ++k) f.push_back(rim[(q * arc + k) % rim.size()]);
    faces.push_back(f);
  }
  collect_shared(faces, s);
  for (auto& [a, b] : s.inner_edges) a = rotate(a), b = rotate(b);
  for (int j = 1; j < n; ++j)
    for (int i = 1; i < n; ++i) s.inner_vertices.push_back(rotate(p[j * (n + 1) + i]));
  s.inner_vertices.push_back(rotate(centre));
  for (const auto& f : faces) {
    std::vector<Vec3> r;
    for (const Vec3& v : f) r.push_back(rotate(v));
    s.scene.add_polygon(r.data(), uint32_t(r.size()), m, Side::both);
    // The triangulation's diagonals are inner edges too (one polygon on each side of them).
    const uint32_t m = uint32_t(r.size());
    for (const auto& t : triangulate_polygon(r))
      for (int k = 0; k < 3; ++k) {
        const uint32_t i = t[k], j = t[(k + 1) % 3];
        if ((i + 1) % m != j && (j + 1) % m != i) s.inner_edges.push_back({r[i], r[j]});
      }
  }
  return s;
}

TEST(SharedEdges, RaysThroughSharedEdgesNeverMissBoth) {
  std::vector<Sheet> sheets{triangle_sheet(), polygon_sheet()};
  struct Shot {
    Ray ray;
    RefHit ref;
  };
  std::vector<std::vector<Shot>> shots(sheets.size());
  const uint64_t per_sheet = scaled_rays(20000);
  for (std::size_t k = 0; k < sheets.size(); ++k) {
    Rng rng(21 + k);
    const auto& edges = sheets[k].inner_edges;
    for (uint64_t i = 0; i < per_sheet; ++i) {
      const auto& [a, b] = edges[rng.below(uint32_t(edges.size()))];
      const auto& verts = sheets[k].inner_vertices;
      const Vec3 target = i % 5 == 0 ? verts[rng.below(uint32_t(verts.size()))]
                                     : a + float(rng.uniform(0.01, 0.99)) * (b - a);
      // Not grazing: rotating the sheet into place leaves its vertices ~1e-8 off one plane,
      // and a ray within a few degrees of that plane may cross the sheet where rounding says.
      DVec3 off = rng.unit_vector();
      while (std::fabs(glm::dot(off, kSheetNormal)) < 0.05) off = rng.unit_vector();
      Ray r;
      r.org = target + Vec3(3.0 * off);
      r.dir = target - r.org;
      Shot s{r, {}};
      if (i % 8 == 0) s.ref = reference_closest(sheets[k].scene, r);
      shots[k].push_back(s);
    }
  }
  for_each_variant("2 shared edges", strategy_variants(), [&](const StrategyVariant& v,
                                                             Tally& tally, std::string& note) {
    note = "rays at shared-edge points and vertices that miss (or are not occluded); error: t vs "
           "reference on every 8th ray";
    for (std::size_t k = 0; k < sheets.size(); ++k) {
      const BuiltStrategy s(sheets[k].scene, v);
      for (std::size_t i = 0; i < shots[k].size(); ++i) {
        const Ray& r = shots[k][i].ray;
        ++tally.rays;
        Hit h;
        if (!s->intersect(r, h) || !s->occluded(r)) {
          tally.fail(sheets[k].name + ": passed between neighbours " + describe(r) +
                     versus(h, reference_closest(sheets[k].scene, r)));
          continue;
        }
        if (i % 8 == 0) {
          const double e = shots[k][i].ref.found() ? triangle_t_ratio(r, h.t, shots[k][i].ref)
                                                   : INFINITY;
          tally.error(e);
          if (!(e <= 1.0)) tally.fail(sheets[k].name + ": t off the reference " + describe(r));
        }
      }
    }
  });
}

}  // namespace
}  // namespace cb::test
