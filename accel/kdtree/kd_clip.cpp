// Primitive/box clipping for the perfect splits: Sutherland-Hodgman against the six faces, in
// double on float vertices, so the bounds are those of the clipped polygon up to one rounding.
#include "accel/kdtree/kd_clip.hpp"

#include <algorithm>

#include "accel/common/overlap.hpp"

namespace cb {
namespace {

// A convex polygon gains at most one vertex per clipping plane (3 + 6); rounding can make a
// nearly degenerate one a little non-convex, so there is room for more, and past that room the
// clip falls back to the bounding box (still conservative).
constexpr int kMaxClipVertices = 32;

struct ClipPolygon {
  DVec3 v[kMaxClipVertices];
  int n = 0;
};

enum class Clipped : uint8_t { unchanged, clipped, out_of_room };

// Keeps the part of `in` on the inner side of the plane x[axis] = plane (above it when
// `keep_above`) in `out`; `unchanged` (and `out` untouched) when every vertex is on that side
// or in the plane, as clipping would only copy the polygon.
Clipped clip_by_plane(const ClipPolygon& in, int axis, double plane, bool keep_above,
                      ClipPolygon& out) {
  double d[kMaxClipVertices];  // signed distances to the plane, positive inside
  bool all_inside = true;
  for (int i = 0; i < in.n; ++i) {
    d[i] = keep_above ? in.v[i][axis] - plane : plane - in.v[i][axis];
    all_inside &= d[i] >= 0.0;
  }
  if (all_inside) return Clipped::unchanged;
  out.n = 0;
  for (int i = 0; i < in.n; ++i) {
    const int k = i + 1 == in.n ? 0 : i + 1;
    const DVec3& p = in.v[i];
    const DVec3& q = in.v[k];
    const double dp = d[i], dq = d[k];
    if (dp >= 0.0) {
      if (out.n == kMaxClipVertices) return Clipped::out_of_room;
      out.v[out.n++] = p;
    }
    if ((dp >= 0.0) != (dq >= 0.0)) {  // the edge crosses the plane strictly
      if (out.n == kMaxClipVertices) return Clipped::out_of_room;
      DVec3 x = p + (q - p) * (dp / (dp - dq));
      x[axis] = plane;
      out.v[out.n++] = x;
    }
  }
  return Clipped::clipped;
}

Box3 intersection(const Box3& a, const Box3& b) {
  return Box3{glm::max(a.lo, b.lo), glm::min(a.hi, b.hi)};
}

}  // namespace

bool clip_triangle_bounds(const Vec3& v0, const Vec3& v1, const Vec3& v2, const Box3& box,
                          Box3& out) {
  ClipPolygon buf[2];
  buf[0].v[0] = DVec3(v0), buf[0].v[1] = DVec3(v1), buf[0].v[2] = DVec3(v2);
  buf[0].n = 3;
  int cur = 0;
  for (int axis = 0; axis < 3; ++axis)
    for (int above = 1; above >= 0; --above) {
      const double plane = above ? box.lo[axis] : box.hi[axis];
      const Clipped c = clip_by_plane(buf[cur], axis, plane, above, buf[cur ^ 1]);
      if (c == Clipped::unchanged) continue;
      if (c == Clipped::out_of_room) {
        Box3 b;
        b.extend(v0), b.extend(v1), b.extend(v2);
        out = intersection(b, box);
        return !out.empty();
      }
      cur ^= 1;
      if (buf[cur].n == 0) return false;
    }
  DVec3 lo = buf[cur].v[0], hi = buf[cur].v[0];
  for (int i = 1; i < buf[cur].n; ++i) {
    lo = glm::min(lo, buf[cur].v[i]);
    hi = glm::max(hi, buf[cur].v[i]);
  }
  out = intersection(Box3{Vec3(lo), Vec3(hi)}, box);
  return !out.empty();
}

bool clipped_bounds(const PrimitiveSet& prims, uint32_t id, const Box3& box, Box3& out) {
  switch (prims.type(id)) {
    case PrimType::triangle: {
      const auto& t = prims.triangle(id);
      return clip_triangle_bounds(t.v0, t.v1, t.v2, box, out);
    }
    case PrimType::polygon: {
      // A triangle wholly inside the box adds its own bounds, one wholly outside nothing (what
      // clipping gives them); only those crossing a face are clipped.
      Box3 all;
      for (const auto& t : prims.polygon_triangles(id)) {
        Box3 tb;
        tb.extend(t.v0), tb.extend(t.v1), tb.extend(t.v2);
        if (!box_box_overlap(tb, box)) continue;
        if (box.contains(tb.lo) && box.contains(tb.hi)) {
          all.extend(tb);
          continue;
        }
        Box3 part;
        if (clip_triangle_bounds(t.v0, t.v1, t.v2, box, part)) all.extend(part);
      }
      out = all;
      return !all.empty();
    }
    case PrimType::sphere:
    case PrimType::cone:
      break;
  }
  out = intersection(prims.bounds(id), box);  // conservative for spheres and cones
  return !out.empty();
}

}  // namespace cb
