#include "scene/triangulate.hpp"

#include <cmath>

namespace cb {
namespace {

struct P2 {
  double x, y;
};

double cross2(P2 o, P2 a, P2 b) { return (a.x - o.x) * (b.y - o.y) - (a.y - o.y) * (b.x - o.x); }

// p inside or on the boundary of the counter-clockwise triangle abc.
bool in_triangle(P2 p, P2 a, P2 b, P2 c) {
  return cross2(a, b, p) >= 0 && cross2(b, c, p) >= 0 && cross2(c, a, p) >= 0;
}

}  // namespace

DVec3 newell_normal(std::span<const Vec3> v) {
  DVec3 n(0.0);
  const std::size_t count = v.size();
  for (std::size_t i = 0; i < count; ++i) {
    const DVec3 a(v[i]), b(v[(i + 1) % count]);
    n.x += (a.y - b.y) * (a.z + b.z);
    n.y += (a.z - b.z) * (a.x + b.x);
    n.z += (a.x - b.x) * (a.y + b.y);
  }
  return n;
}

std::vector<std::array<uint32_t, 3>> triangulate_polygon(std::span<const Vec3> v) {
  std::vector<std::array<uint32_t, 3>> tris;
  const uint32_t n = uint32_t(v.size());
  if (n < 3) return tris;
  const DVec3 normal = newell_normal(v);
  const double len = glm::length(normal);
  if (!(len > 0.0) || !std::isfinite(len)) return tris;

  // Project along the dominant normal axis, keeping counter-clockwise orientation.
  const DVec3 an = glm::abs(normal);
  const int drop = an.x > an.y ? (an.x > an.z ? 0 : 2) : (an.y > an.z ? 1 : 2);
  const int ax = (drop + 1) % 3, ay = (drop + 2) % 3;
  const bool flip = normal[drop] < 0.0;
  std::vector<P2> p(n);
  for (uint32_t i = 0; i < n; ++i) {
    p[i] = {double(v[i][ax]), double(v[i][ay])};
    if (flip) p[i].x = -p[i].x;
  }

  if (n == 3) {
    tris.push_back({0, 1, 2});
    return tris;
  }

  std::vector<uint32_t> next(n), prev(n);
  for (uint32_t i = 0; i < n; ++i) {
    next[i] = (i + 1) % n;
    prev[i] = (i + n - 1) % n;
  }
  auto convex = [&](uint32_t i) { return cross2(p[prev[i]], p[i], p[next[i]]) > 0; };
  auto is_ear = [&](uint32_t i) {
    if (!convex(i)) return false;
    const uint32_t a = prev[i], c = next[i];
    for (uint32_t j = next[c]; j != a; j = next[j]) {
      if (convex(j)) continue;  // only reflex vertices can lie inside an ear
      if (in_triangle(p[j], p[a], p[i], p[c])) return false;
    }
    return true;
  };

  uint32_t remaining = n, i = 0, stall = 0;
  while (remaining > 3) {
    if (is_ear(i)) {
      tris.push_back({prev[i], i, next[i]});
      next[prev[i]] = next[i];
      prev[next[i]] = prev[i];
      --remaining;
      stall = 0;
      i = prev[i];
    } else {
      i = next[i];
      // A full lap without an ear: collinear or self-touching outline. Clip the next convex
      // (or, failing that, any) vertex so the loop always terminates.
      if (++stall > remaining) {
        uint32_t j = i;
        for (uint32_t k = 0; k < remaining && !convex(j); ++k) j = next[j];
        if (convex(j)) tris.push_back({prev[j], j, next[j]});
        next[prev[j]] = next[j];
        prev[next[j]] = prev[j];
        --remaining;
        stall = 0;
        i = prev[j];
      }
    }
  }
  if (cross2(p[prev[i]], p[i], p[next[i]]) != 0) tris.push_back({prev[i], i, next[i]});
  return tris;
}

}  // namespace cb
