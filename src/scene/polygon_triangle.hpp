// One triangle of a polygon's triangulation tested on its own, for strategies that index a
// polygon's triangles separately (the BVH with polygons=triangles) rather than the polygon as
// one primitive. The answer is exactly PrimitiveSet's for the polygon: the same watertight
// kernel on the same vertices, and a hit reports prim = the polygon's id, sub = the triangle's
// index in triangulation order. Counted as a triangle test (prim_triangle / hit_triangle: the
// work done is one ray/triangle kernel call, see core/stats.hpp).
#pragma once

#include <cstdint>

#include "core/prepared_ray.hpp"
#include "core/ray.hpp"
#include "core/stats.hpp"
#include "scene/primitive_set.hpp"
#include "scene/ray_triangle.hpp"

namespace cb {

struct PolygonTriangle {
  Vec3 v0, v1, v2;
  Side side;
  uint32_t sub;   // the triangle's index in triangulate_polygon's order (Hit::sub)
  uint32_t prim;  // the polygon's primitive id
};
static_assert(sizeof(PolygonTriangle) == 48);

// Brute force's closest-hit order on triangle granularity. Brute force takes, per polygon, the
// nearest of its triangles, the lower triangle index on an exact tie (PrimitiveSet::
// test_polygon), and over primitives the nearest, the lower id on a tie (cb::closer). Both
// together are the lexicographic order on (t, prim, sub), which holds whatever order the
// triangles of all polygons are visited in.
inline bool closer_triangle_of(float t, uint32_t prim, uint32_t sub, const Hit& best) {
  return t < best.t || (t == best.t && (prim < best.prim || (prim == best.prim && sub < best.sub)));
}

// True when the hit may lie on the triangle's boundary: an edge function exactly 0 (u or v is
// then 0; the third, 1 - u - v, cannot be recovered exactly, so a sum within 2^-20 of 1 counts,
// a bound four times the rounding of u + v for an exact zero). Only there can a ray hit two
// triangles of one polygon (watertight edges; ear clipping does not overlap triangles).
inline bool on_triangle_boundary(const TriangleHit& h) {
  return h.u == 0.0f || h.v == 0.0f || double(h.u) + double(h.v) >= 1.0 - 0x1p-20;
}

// Closest-hit step on [r.tmin, best.t]; replaces `best` when the hit comes first in that order.
// A hit on the triangle's boundary may tie with a neighbouring triangle of the polygon whose
// leaf the traversal has culled or not reached (a box's entry distance can round above an
// equal t), so it is settled as brute force settles it: by PrimitiveSet's test of the whole
// polygon (counted as one prim_polygon test, so prim_polygon stays zero on rays that hit no
// shared edge; rare). That answer is brute force's as far as the polygon's own BVH is
// conservative: exact but for a slab entry distance rounding above an equal t (an open issue
// of core/ray_box.hpp that brute force's polygon test shares).
template <class Stats>
inline bool intersect_polygon_triangle(const PrimitiveSet& prims, const PolygonTriangle& t,
                                       const PreparedRay& r, Hit& best, Stats& stats) {
  if constexpr (Stats::counting) stats.add(Counter::prim_triangle);
  TriangleHit th;
  if (!intersect_triangle(t.v0, t.v1, t.v2, t.side, r, r.tmin, best.t, th)) return false;
  if constexpr (Stats::counting) stats.add(Counter::hit_triangle);
  if (on_triangle_boundary(th)) {
    // The polygon's own answer on the ray's whole interval, as brute force computes it: its
    // nearest triangle, the lowest index on a tie (this triangle is among the candidates).
    // Settled before the comparison with `best`, since a neighbour may be an ulp nearer. The
    // interval is the ray's, not [r.tmin, best.t]: with the limit already at this polygon's
    // t, its own BVH may cull the very triangle that brute force (which meets the polygon
    // with a farther limit) finds.
    Hit whole;
    whole.t = r.tmax;
    if (prims.intersect(t.prim, r, whole, stats)) {
      if (best.prim != t.prim && !closer_triangle_of(whole.t, t.prim, whole.sub, best))
        return false;
      best = whole;  // also when `best` is this polygon's: this is its final answer
      return true;
    }
  }
  if (!closer_triangle_of(th.t, t.prim, t.sub, best)) return false;
  best.t = th.t, best.prim = t.prim, best.u = th.u, best.v = th.v, best.sub = t.sub;
  return true;
}

// Any hit on [r.tmin, r.tmax] of one triangle (a split polygon's, or a triangle copied into a
// leaf: anything with v0, v1, v2 and side), counted as PrimitiveSet::occludes counts a
// triangle. A split polygon occludes exactly when one of its triangles does.
// The counters of a triangle tested from a copy: a copied polygon of one triangle (a leaf
// triangle with is_polygon set) counts as the polygon, as PrimitiveSet counts it; a split
// polygon's triangle (PolygonTriangle) or a plain triangle counts as a triangle.
template <class Triangle>
inline Counter prim_counter_of(const Triangle& t) {
  if constexpr (requires { t.is_polygon; })
    if (t.is_polygon) return Counter::prim_polygon;
  return Counter::prim_triangle;
}
template <class Triangle>
inline Counter hit_counter_of(const Triangle& t) {
  if constexpr (requires { t.is_polygon; })
    if (t.is_polygon) return Counter::hit_polygon;
  return Counter::hit_triangle;
}

template <class Triangle, class Stats>
inline bool occludes_counted_triangle(const Triangle& t, const PreparedRay& r, Stats& stats) {
  if constexpr (Stats::counting) stats.add(prim_counter_of(t));
  TriangleHit th;
  if (!intersect_triangle(t, r, r.tmin, r.tmax, th)) return false;
  if constexpr (Stats::counting) stats.add(hit_counter_of(t));
  return true;
}

}  // namespace cb
