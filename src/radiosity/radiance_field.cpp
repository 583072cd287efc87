#include "radiosity/radiance_field.hpp"

#include <algorithm>
#include <cmath>
#include <map>

namespace cb {
namespace {

// A grid vertex's identity within one side of one primitive, shared by every sub-triangle that
// has it as a corner: a corner of the triangulation by its vertex, a point on an edge by the
// edge's two vertices and its step from the lower one, an inner point by triangle and step.
using VertexKey = std::array<uint64_t, 4>;

VertexKey vertex_key(uint64_t prim_side, uint32_t base, const std::array<uint32_t, 3>& corner,
                     const std::array<uint32_t, 3>& weight) {
  int zeros = 0;
  for (const uint32_t w : weight) zeros += w == 0;
  if (zeros == 2) {
    for (int k = 0; k < 3; ++k)
      if (weight[k] != 0) return {prim_side, 0, corner[k], 0};
  }
  if (zeros == 1) {
    int p = -1, q = -1;
    for (int k = 0; k < 3; ++k)
      if (weight[k] != 0) (p < 0 ? p : q) = k;
    if (corner[p] > corner[q]) std::swap(p, q);
    return {prim_side, 1, uint64_t(corner[p]) << 32 | corner[q], weight[q]};
  }
  return {prim_side, 2, base, uint64_t(weight[1]) << 32 | weight[2]};
}

// The sub-triangle holding grid point (gx, gy) of an n × n grid, and its three corner weights.
struct SubTriangle {
  uint32_t i, j;
  bool upper;
  float w[3];
};
SubTriangle sub_triangle(uint32_t n, float gx, float gy) {
  SubTriangle t;
  t.j = std::min(uint32_t(std::max(gy, 0.0f)), n - 1);
  t.i = std::min(uint32_t(std::max(gx, 0.0f)), n - 1 - t.j);
  const float fx = gx - float(t.i), fy = gy - float(t.j);
  t.upper = fx + fy > 1.0f && t.i + t.j + 2 <= n;
  if (!t.upper) {
    t.w[1] = fx, t.w[2] = fy, t.w[0] = 1.0f - fx - fy;
  } else {
    const float beta = float(t.i + 1) - gx, alpha = gy - float(t.j) - beta;
    t.w[0] = 1.0f - alpha - beta, t.w[1] = alpha, t.w[2] = beta;
  }
  for (float& w : t.w) w = std::clamp(w, 0.0f, 1.0f);
  return t;
}

}  // namespace

RadianceField::RadianceField(const Scene& scene, const Mesh& mesh, std::vector<Vec3> radiance,
                             bool interpolate)
    : scene_(scene), mesh_(mesh), radiance_(std::move(radiance)), interpolate_(interpolate) {
  if (!interpolate_) return;
  corners_.assign(mesh.patches.size(), {0, 0, 0});
  std::map<VertexKey, uint32_t> ids;
  std::vector<float> weights;
  for (uint32_t prim = 0; prim < mesh.prims.size(); ++prim) {
    const PrimRef ref = scene.prims[prim];
    if (ref.type != PrimType::triangle && ref.type != PrimType::polygon) continue;
    const PrimPatches& where = mesh.prims[prim];
    const uint32_t n = where.n;
    for (int side = 0; side < 2; ++side) {
      if (where.first[side] == PrimPatches::kNone) continue;
      const uint64_t prim_side = uint64_t(prim) << 1 | uint64_t(side);
      for (uint32_t base = 0; base < where.triangles; ++base) {
        std::array<uint32_t, 3> corner{0, 1, 2};
        if (ref.type == PrimType::polygon)
          corner = mesh.polygon_triangles[mesh.polygon_first_triangle[ref.index] + base];
        for (uint32_t j = 0; j < n; ++j)
          for (uint32_t i = 0; i + j < n; ++i)
            for (int upper = 0; upper < 2; ++upper) {
              if (upper && i + j + 2 > n) continue;
              const uint32_t patch =
                  where.first[side] + base * n * n + sub_triangle_index(n, i, j, upper);
              const std::array<std::array<uint32_t, 2>, 3> at =
                  upper ? std::array<std::array<uint32_t, 2>, 3>{{{i + 1, j}, {i + 1, j + 1}, {i, j + 1}}}
                        : std::array<std::array<uint32_t, 2>, 3>{{{i, j}, {i + 1, j}, {i, j + 1}}};
              for (int k = 0; k < 3; ++k) {
                const std::array<uint32_t, 3> w{n - at[k][0] - at[k][1], at[k][0], at[k][1]};
                const auto [it, added] =
                    ids.try_emplace(vertex_key(prim_side, base, corner, w), uint32_t(ids.size()));
                if (added) vertex_values_.emplace_back(0.0f), weights.push_back(0.0f);
                const float area = mesh.patches[patch].area;
                vertex_values_[it->second] += area * radiance_[patch];
                weights[it->second] += area;
                corners_[patch][k] = it->second;
              }
            }
      }
    }
  }
  for (std::size_t v = 0; v < vertex_values_.size(); ++v)
    if (weights[v] > 0.0f) vertex_values_[v] /= weights[v];
}

Vec3 RadianceField::radiance(const SurfacePoint& s, const Hit& hit) const {
  const bool back = glm::dot(s.nf, s.ng) < 0.0f;
  const PatchLocation at = mesh_.locate(scene_, hit.prim, back, s.p, hit.u, hit.v, hit.sub);
  if (at.patch == PrimPatches::kNone) return Vec3(0.0f);
  if (!interpolate_) return radiance_[at.patch];
  const PrimPatches& where = mesh_.prims[hit.prim];
  const PrimType type = scene_.prims[hit.prim].type;
  return interpolated(at, where, where.first[back ? 1 : 0],
                      type == PrimType::triangle || type == PrimType::polygon);
}

Vec3 RadianceField::interpolated(const PatchLocation& at, const PrimPatches& where,
                                 uint32_t first, bool triangles) const {
  if (triangles) {
    const SubTriangle t = sub_triangle(where.n, at.gx, at.gy);
    const auto& c = corners_[at.patch];
    return t.w[0] * vertex_values_[c[0]] + t.w[1] * vertex_values_[c[1]] +
           t.w[2] * vertex_values_[c[2]];
  }
  // Cells: bilinear between centres, periodic in azimuth. In the first parameter a sphere's
  // two polar bands meet at a pole, whose value is its band's mean; a cone is clamped at its
  // ends.
  const int n = int(where.n), m = int(where.m);
  const float t = at.gy - 0.5f;
  const float t_floor = std::floor(t);
  const float ft = t - t_floor;
  const int j0 = ((int(t_floor) % m) + m) % m, j1 = (j0 + 1) % m;
  const auto band = [&](int i) {
    const Vec3* row = radiance_.data() + first + std::size_t(i) * std::size_t(m);
    return (1.0f - ft) * row[j0] + ft * row[j1];
  };
  const auto pole = [&](int i) {
    const Vec3* row = radiance_.data() + first + std::size_t(i) * std::size_t(m);
    Vec3 sum(0.0f);
    for (int j = 0; j < m; ++j) sum += row[j];
    return sum / float(m);
  };
  const bool sphere = scene_.prims[mesh_.patches[first].prim].type == PrimType::sphere;
  const float s = at.gx - 0.5f;
  if (sphere && s < 0.0f) return glm::mix(pole(0), band(0), std::clamp(at.gx / 0.5f, 0.0f, 1.0f));
  if (sphere && s > float(n - 1))
    return glm::mix(pole(n - 1), band(n - 1), std::clamp((float(n) - at.gx) / 0.5f, 0.0f, 1.0f));
  const float sc = std::clamp(s, 0.0f, float(n - 1));
  const int i0 = std::min(int(sc), n - 1), i1 = std::min(i0 + 1, n - 1);
  const float fs = sc - float(i0);
  return (1.0f - fs) * band(i0) + fs * band(i1);
}

}  // namespace cb
