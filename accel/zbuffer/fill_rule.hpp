// Triangle setup for scan conversion on the sample grid (y down): edge functions oriented so the
// interior is positive, their distances in samples, and the top-left fill rule that puts a
// sample lying exactly on an edge shared by two triangles into exactly one of them.
#pragma once

#include <cmath>

namespace cb {

struct Point2 {
  double x, y;
};

struct Edge2 {
  double ax, ay, dx, dy;  // origin a and direction b - a, oriented interior-left in y-down
  double inv_length;      // 1 / |b - a| (0 for a zero-length edge)
  bool inclusive;         // top-left: a sample exactly on this edge is inside
  double value(double x, double y) const { return dx * (y - ay) - dy * (x - ax); }
  double distance(double x, double y) const { return value(x, y) * inv_length; }
};

struct Triangle2 {
  Edge2 edge[3];
  bool degenerate;  // zero area or a zero-length edge: no sample is inside by the rule
};

inline Triangle2 setup_triangle(Point2 p0, Point2 p1, Point2 p2) {
  const double area = (p1.x - p0.x) * (p2.y - p0.y) - (p1.y - p0.y) * (p2.x - p0.x);
  if (area < 0) std::swap(p1, p2);
  const Point2 v[3] = {p0, p1, p2};
  Triangle2 t{};
  t.degenerate = !(area != 0);
  for (int i = 0; i < 3; ++i) {
    const Point2 a = v[i], b = v[(i + 1) % 3];
    Edge2& e = t.edge[i];
    e.ax = a.x, e.ay = a.y, e.dx = b.x - a.x, e.dy = b.y - a.y;
    const double len = std::hypot(e.dx, e.dy);
    e.inv_length = len > 0 ? 1.0 / len : 0.0;
    t.degenerate = t.degenerate || !(len > 0);
    // The gradient of value() is the inward normal (-dy, dx): a left edge has the interior to
    // its right (normal.x > 0), a top edge is horizontal with the interior below (normal.y > 0).
    e.inclusive = -e.dy > 0 || (e.dy == 0 && e.dx > 0);
  }
  return t;
}

// The top-left rule: strictly inside every edge, or exactly on an inclusive one.
inline bool top_left_covers(const Triangle2& t, double x, double y) {
  if (t.degenerate) return false;
  for (const Edge2& e : t.edge) {
    const double v = e.value(x, y);
    if (v < 0 || (v == 0 && !e.inclusive)) return false;
  }
  return true;
}

// Signed distance (in samples) of (x, y) to the triangle's nearest edge line, positive inside.
inline double inner_distance(const Triangle2& t, double x, double y) {
  double d = INFINITY;
  for (const Edge2& e : t.edge) d = std::fmin(d, e.distance(x, y));
  return d;
}

}  // namespace cb
