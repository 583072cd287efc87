// What a strategy sees of a scene: primitive count, bounds and centroids by id, and the exact
// ray/primitive test of primitive i, templated on the stats policy. Geometry is copied into
// compact, intersection-ready arrays (polygons pre-triangulated, cone frames precomputed).
// Strategies never know about materials.
#pragma once

#include <span>
#include <vector>

#include "core/bounds.hpp"
#include "core/prepared_ray.hpp"
#include "core/stats.hpp"
#include "core/ray_box.hpp"
#include "scene/polygon_bvh.hpp"
#include "scene/ray_cone.hpp"
#include "scene/ray_sphere.hpp"
#include "scene/ray_triangle.hpp"
#include "scene/scene.hpp"

namespace cb {

class PrimitiveSet {
 public:
  explicit PrimitiveSet(const Scene& scene);

  uint32_t size() const { return uint32_t(code_.size()); }
  PrimType type(uint32_t id) const { return PrimType(code_[id] >> kTypeShift); }
  const Box3& bounds(uint32_t id) const { return bounds_[id]; }
  Vec3 centroid(uint32_t id) const { return centroids_[id]; }
  const Box3& scene_bounds() const { return scene_bounds_; }
  std::size_t bytes() const;

  // Closest-hit step: tests primitive `id` against the ray on [r.tmin, best.t] and replaces
  // `best` when the hit is closer (ties to the lower id). Returns true when it did.
  template <class Stats>
  bool intersect(uint32_t id, const PreparedRay& r, Hit& best, Stats& stats) const;
  // Any hit on [r.tmin, r.tmax].
  template <class Stats>
  bool occludes(uint32_t id, const PreparedRay& r, Stats& stats) const;

  // Geometry access for strategies that need more than a box (bounding spheres, exact
  // primitive/box overlap, rasterisation).
  struct SphereData { Vec3 center; float radius; Side side; };
  using TriangleData = cb::TriangleData;
  struct PolygonData {
    uint32_t first_triangle, triangle_count;
    uint32_t first_node;  // into poly_nodes_, when triangle_count > kPolygonBvhMinTriangles
  };
  const SphereData& sphere(uint32_t id) const { return spheres_[index(id)]; }
  const TriangleData& triangle(uint32_t id) const { return triangles_[index(id)]; }
  std::span<const TriangleData> polygon_triangles(uint32_t id) const {
    const PolygonData& p = polygons_[index(id)];
    return {poly_triangles_.data() + p.first_triangle, p.triangle_count};
  }
  const ConeFrame& cone(uint32_t id) const { return cones_[index(id)]; }

 private:
  static constexpr uint32_t kTypeShift = 30;
  static constexpr uint32_t kIndexMask = (1u << kTypeShift) - 1;
  uint32_t index(uint32_t id) const { return code_[id] & kIndexMask; }

  // One test of primitive `id` on [tmin, tmax]; fills t/u/v/sub on a hit.
  bool test(uint32_t id, const PreparedRay& r, float tmax, Hit& h) const;
  bool test_polygon(const PolygonData& p, const PreparedRay& r, float tmax, Hit& h) const;

  std::vector<uint32_t> code_;  // type << 30 | index into the per-type array
  std::vector<Box3> bounds_;
  std::vector<Vec3> centroids_;
  Box3 scene_bounds_;
  std::vector<SphereData> spheres_;
  std::vector<TriangleData> triangles_;
  std::vector<PolygonData> polygons_;
  std::vector<TriangleData> poly_triangles_;
  std::vector<PolyNode> poly_nodes_;
  std::vector<ConeFrame> cones_;
};

inline bool PrimitiveSet::test(uint32_t id, const PreparedRay& r, float tmax, Hit& h) const {
  const uint32_t i = index(id);
  switch (type(id)) {
    case PrimType::sphere: {
      const SphereData& s = spheres_[i];
      return intersect_sphere(s.center, s.radius, s.side, r, r.tmin, tmax, h.t);
    }
    case PrimType::triangle: {
      const TriangleData& t = triangles_[i];
      TriangleHit th;
      if (!intersect_triangle(t.v0, t.v1, t.v2, t.side, r, r.tmin, tmax, th)) return false;
      h.t = th.t, h.u = th.u, h.v = th.v, h.sub = 0;
      return true;
    }
    case PrimType::polygon:
      return test_polygon(polygons_[i], r, tmax, h);
    case PrimType::cone:
      return intersect_cone(cones_[i], r, r.tmin, tmax, h.t);
  }
  return false;
}

// The polygon's triangles are coplanar: the nearest hit wins, the lower triangle index on an
// exact tie, whatever order the triangles are visited in.
inline bool PrimitiveSet::test_polygon(const PolygonData& p, const PreparedRay& r, float tmax,
                                       Hit& h) const {
  bool found = false;
  float limit = tmax;
  auto try_triangle = [&](uint32_t k) {
    const TriangleData& t = poly_triangles_[p.first_triangle + k];
    TriangleHit th;
    if (intersect_triangle(t.v0, t.v1, t.v2, t.side, r, r.tmin, limit, th) &&
        (!found || th.t < h.t || (th.t == h.t && k < h.sub))) {
      h.t = th.t, h.u = th.u, h.v = th.v, h.sub = k;
      limit = th.t;
      found = true;
    }
  };
  if (p.triangle_count <= kPolygonBvhMinTriangles) {
    for (uint32_t k = 0; k < p.triangle_count; ++k) try_triangle(k);
    return found;
  }
  const PolyNode* nodes = poly_nodes_.data() + p.first_node;
  uint32_t stack[64];
  int sp = 0;
  uint32_t index = 0;
  for (;;) {
    const PolyNode& n = nodes[index];
    float tnear;
    if (slab_test(n.box, r, limit, tnear)) {
      if (n.count > 0) {
        for (uint32_t k = 0; k < n.count; ++k) try_triangle(n.offset + k);
      } else {
        stack[sp++] = n.offset;
        index = index + 1;
        continue;
      }
    }
    if (sp == 0) return found;
    index = stack[--sp];
  }
}

namespace detail {
inline Counter prim_counter(PrimType t) {
  return Counter(uint8_t(Counter::prim_sphere) + uint8_t(t));
}
inline Counter hit_counter(PrimType t) { return Counter(uint8_t(Counter::hit_sphere) + uint8_t(t)); }
}  // namespace detail

template <class Stats>
bool PrimitiveSet::intersect(uint32_t id, const PreparedRay& r, Hit& best, Stats& stats) const {
  if constexpr (Stats::counting) stats.add(detail::prim_counter(type(id)));
  Hit h;
  if (!test(id, r, best.t, h)) return false;
  if constexpr (Stats::counting) stats.add(detail::hit_counter(type(id)));
  if (!closer(h.t, id, best)) return false;
  h.prim = id;
  best = h;
  return true;
}

template <class Stats>
bool PrimitiveSet::occludes(uint32_t id, const PreparedRay& r, Stats& stats) const {
  if constexpr (Stats::counting) stats.add(detail::prim_counter(type(id)));
  Hit h;
  if (!test(id, r, r.tmax, h)) return false;
  if constexpr (Stats::counting) stats.add(detail::hit_counter(type(id)));
  return true;
}

}  // namespace cb
