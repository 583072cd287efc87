// Areas of primitives and of their parts inside a box: Sutherland-Hodgman clipping of each
// triangle by the six faces for planar primitives, cell centres for curved ones.
#include "accel/common/area_in_box.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <utility>
#include <vector>

#include "accel/common/overlap.hpp"

namespace cb {
namespace {

// A triangle clipped by six planes has at most 9 vertices; rounding can make a nearly
// degenerate one a little non-convex and cross a plane more often, so there is room for more
// (and past it the clip drops vertices rather than write beyond the buffer).
constexpr int kMaxVertices = 32;

struct ClipPolygon {
  DVec3 v[kMaxVertices];
  int n = 0;
};

// The part of `in` with x[axis] >= plane (keep_above) or <= plane.
void clip(const ClipPolygon& in, int axis, double plane, bool keep_above, ClipPolygon& out) {
  out.n = 0;
  for (int i = 0; i < in.n; ++i) {
    const DVec3& p = in.v[i];
    const DVec3& q = in.v[(i + 1) % in.n];
    const double dp = keep_above ? p[axis] - plane : plane - p[axis];
    const double dq = keep_above ? q[axis] - plane : plane - q[axis];
    if (out.n + 2 > kMaxVertices) return;
    if (dp >= 0.0) out.v[out.n++] = p;
    if ((dp >= 0.0) != (dq >= 0.0)) {
      DVec3 x = p + (q - p) * (dp / (dp - dq));
      x[axis] = plane;
      out.v[out.n++] = x;
    }
  }
}

double polygon_area(const ClipPolygon& p) {
  DVec3 sum(0.0);
  for (int i = 1; i + 1 < p.n; ++i) sum += glm::cross(p.v[i] - p.v[0], p.v[i + 1] - p.v[0]);
  return 0.5 * glm::length(sum);
}

bool inside(const Box3& box, const Box3& b) {
  return b.lo.x >= box.lo.x && b.lo.y >= box.lo.y && b.lo.z >= box.lo.z && b.hi.x <= box.hi.x &&
         b.hi.y <= box.hi.y && b.hi.z <= box.hi.z;
}

// Two unit vectors perpendicular to the unit vector `a` and to each other.
void basis(const DVec3& a, DVec3& u, DVec3& v) {
  const DVec3 helper = std::abs(a.x) < 0.9 ? DVec3(1, 0, 0) : DVec3(0, 1, 0);
  u = glm::normalize(glm::cross(a, helper));
  v = glm::cross(a, u);
}

// The sectors' centre directions (cos, sin).
const std::vector<std::pair<double, double>>& sector_directions() {
  static const std::vector<std::pair<double, double>> dirs = [] {
    std::vector<std::pair<double, double>> d;
    for (int j = 0; j < kSurfaceSectors; ++j) {
      const double phi = (j + 0.5) * 2.0 * std::numbers::pi / kSurfaceSectors;
      d.emplace_back(std::cos(phi), std::sin(phi));
    }
    return d;
  }();
  return dirs;
}

bool in_box(const Box3& box, const DVec3& p) { return box.contains(Vec3(p)); }

// The fraction of the circle of radius rho about (cx, cy) inside [x0, x1] x [y0, y1], exactly:
// the circle is cut at its crossings with the four lines, and each arc is in or out by its
// middle.
double arc_fraction_in_rect(double cx, double cy, double rho, double x0, double x1, double y0,
                            double y1) {
  if (!(rho > 0.0)) return cx >= x0 && cx <= x1 && cy >= y0 && cy <= y1 ? 1.0 : 0.0;
  double cuts[10];
  int n = 0;
  const double two_pi = 2.0 * std::numbers::pi;
  const auto at = [&](double dx, double dy) {
    const double a = std::atan2(dy, dx);
    cuts[n++] = a < 0.0 ? a + two_pi : a;
  };
  for (const double x : {x0, x1}) {
    const double dx = x - cx;
    if (std::abs(dx) >= rho) continue;
    const double dy = std::sqrt(rho * rho - dx * dx);
    at(dx, dy), at(dx, -dy);
  }
  for (const double y : {y0, y1}) {
    const double dy = y - cy;
    if (std::abs(dy) >= rho) continue;
    const double dx = std::sqrt(rho * rho - dy * dy);
    at(dx, dy), at(-dx, dy);
  }
  cuts[n++] = 0.0;
  cuts[n++] = two_pi;
  std::sort(cuts, cuts + n);
  double inside = 0.0;
  for (int i = 0; i + 1 < n; ++i) {
    const double span = cuts[i + 1] - cuts[i];
    if (!(span > 0.0)) continue;
    const double mid = 0.5 * (cuts[i] + cuts[i + 1]);
    const double x = cx + rho * std::cos(mid), y = cy + rho * std::sin(mid);
    if (x >= x0 && x <= x1 && y >= y0 && y <= y1) inside += span;
  }
  return inside / two_pi;
}

// Rows of equal height are rows of equal area (Archimedes), so the part of each row between
// the box's z planes is exact, and so is the fraction of its middle circle inside the box's x
// and y range; only the circle's change of radius across a row is neglected.
double sphere_area_in_box(const PrimitiveSet::SphereData& s, const Box3& box) {
  const double r = s.radius;
  const DVec3 c(s.center);
  const double z0 = std::max(double(box.lo.z) - c.z, -r), z1 = std::min(double(box.hi.z) - c.z, r);
  if (!(z1 > z0)) return 0.0;
  const double row = 2.0 * r / kSphereRows;
  double area = 0.0;
  for (int i = 0; i < kSphereRows; ++i) {
    const double a = std::max(-r + i * row, z0), b = std::min(-r + (i + 1) * row, z1);
    if (!(b > a)) continue;
    const double z = 0.5 * (a + b);
    const double rho = std::sqrt(std::max(0.0, r * r - z * z));
    area += 2.0 * std::numbers::pi * r * (b - a) *
            arc_fraction_in_rect(0.0, 0.0, rho, box.lo.x - c.x, box.hi.x - c.x, box.lo.y - c.y,
                                 box.hi.y - c.y);
  }
  return area;
}

double cone_area(const ConeFrame& f) {
  const double r0 = f.base_radius, r1 = f.base_radius + f.slope * f.height;
  return std::numbers::pi * (std::abs(r0) + std::abs(r1)) * f.height *
         std::sqrt(1.0 + double(f.slope) * f.slope);
}

// Rows of equal height weighted by their radius: the midpoint rule, exact for the total area
// since the radius is linear in height.
double cone_area_in_box(const ConeFrame& f, const Box3& box) {
  DVec3 u, v;
  const DVec3 axis(f.axis), base(f.base);
  basis(axis, u, v);
  double in = 0.0, all = 0.0;
  for (int i = 0; i < kSurfaceRows; ++i) {
    const double h = (i + 0.5) * f.height / kSurfaceRows;
    const double radius = f.base_radius + f.slope * h;
    const double w = std::abs(radius);
    all += w * kSurfaceSectors;
    const DVec3 centre = base + axis * h;
    for (const auto& [cos_phi, sin_phi] : sector_directions())
      if (in_box(box, centre + (u * cos_phi + v * sin_phi) * radius)) in += w;
  }
  return all > 0.0 ? cone_area(f) * in / all : 0.0;
}

}  // namespace

double triangle_area(const Vec3& v0, const Vec3& v1, const Vec3& v2) {
  return 0.5 * glm::length(glm::cross(DVec3(v1) - DVec3(v0), DVec3(v2) - DVec3(v0)));
}

double triangle_area_in_box(const Vec3& v0, const Vec3& v1, const Vec3& v2, const Box3& box) {
  ClipPolygon buf[2];
  buf[0].v[0] = DVec3(v0), buf[0].v[1] = DVec3(v1), buf[0].v[2] = DVec3(v2);
  buf[0].n = 3;
  int cur = 0;
  for (int axis = 0; axis < 3; ++axis)
    for (int above = 1; above >= 0; --above) {
      clip(buf[cur], axis, above ? box.lo[axis] : box.hi[axis], above, buf[cur ^ 1]);
      cur ^= 1;
      if (buf[cur].n < 3) return 0.0;
    }
  return polygon_area(buf[cur]);
}

double surface_area(const PrimitiveSet& prims, uint32_t id) {
  switch (prims.type(id)) {
    case PrimType::triangle: {
      const auto& t = prims.triangle(id);
      return triangle_area(t.v0, t.v1, t.v2);
    }
    case PrimType::polygon: {
      double a = 0.0;
      for (const auto& t : prims.polygon_triangles(id)) a += triangle_area(t.v0, t.v1, t.v2);
      return a;
    }
    case PrimType::sphere: {
      const double r = prims.sphere(id).radius;
      return 4.0 * std::numbers::pi * r * r;
    }
    case PrimType::cone:
      return cone_area(prims.cone(id));
  }
  return 0.0;
}

double area_in_box(const PrimitiveSet& prims, uint32_t id, const Box3& box) {
  const Box3& b = prims.bounds(id);
  if (!box_box_overlap(b, box)) return 0.0;
  if (inside(box, b)) return surface_area(prims, id);
  switch (prims.type(id)) {
    case PrimType::triangle: {
      const auto& t = prims.triangle(id);
      return triangle_area_in_box(t.v0, t.v1, t.v2, box);
    }
    case PrimType::polygon: {
      double a = 0.0;
      for (const auto& t : prims.polygon_triangles(id))
        a += triangle_area_in_box(t.v0, t.v1, t.v2, box);
      return a;
    }
    case PrimType::sphere:
      return sphere_area_in_box(prims.sphere(id), box);
    case PrimType::cone:
      return cone_area_in_box(prims.cone(id), box);
  }
  return 0.0;
}

}  // namespace cb
