// Conservative primitive/box overlap tests, in double precision on float inputs so that the only
// slack is the explicit padding of the box.
#include "accel/common/overlap.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/error.hpp"

namespace cb {
namespace {

struct DBox {
  DVec3 c, h;  // centre and half extents
  explicit DBox(const Box3& b)
      : c((DVec3(b.lo) + DVec3(b.hi)) * 0.5), h((DVec3(b.hi) - DVec3(b.lo)) * 0.5) {}
  double radius(const DVec3& n) const {
    return h.x * std::fabs(n.x) + h.y * std::fabs(n.y) + h.z * std::fabs(n.z);
  }
};

// Separated on axis `a` when the triangle's projection [min, max] misses [-r, r].
bool separated(const DVec3& a, const DVec3 v[3], double r) {
  const double p0 = glm::dot(a, v[0]), p1 = glm::dot(a, v[1]), p2 = glm::dot(a, v[2]);
  return std::min({p0, p1, p2}) > r || std::max({p0, p1, p2}) < -r;
}

}  // namespace

Assign parse_assign(const std::string& s) {
  if (s == "exact") return Assign::exact;
  if (s == "bbox") return Assign::bbox;
  throw UsageError("parameter 'assign' must be \"exact\" or \"bbox\", got \"" + s + "\"");
}

float overlap_pad(const Box3& world) {
  const float mag = std::max(max_component(glm::abs(world.lo)), max_component(glm::abs(world.hi)));
  const float m = std::isfinite(mag) && mag > 0.0f ? mag : 1.0f;
  return kPadUlps * std::numeric_limits<float>::epsilon() * m;
}

Box3 padded(const Box3& b, float pad) { return Box3{b.lo - Vec3(pad), b.hi + Vec3(pad)}; }

bool box_box_overlap(const Box3& a, const Box3& b) {
  return a.lo.x <= b.hi.x && b.lo.x <= a.hi.x && a.lo.y <= b.hi.y && b.lo.y <= a.hi.y &&
         a.lo.z <= b.hi.z && b.lo.z <= a.hi.z;
}

bool triangle_box_overlap(const Vec3& v0, const Vec3& v1, const Vec3& v2, const Box3& box) {
  // A vertex in the box is a common point (the test below says so too, at more cost).
  if (box.contains(v0) || box.contains(v1) || box.contains(v2)) return true;
  const DBox b(box);
  const DVec3 v[3] = {DVec3(v0) - b.c, DVec3(v1) - b.c, DVec3(v2) - b.c};
  // The box's face normals: the triangle's bounds against the box.
  for (int a = 0; a < 3; ++a) {
    if (std::min({v[0][a], v[1][a], v[2][a]}) > b.h[a]) return false;
    if (std::max({v[0][a], v[1][a], v[2][a]}) < -b.h[a]) return false;
  }
  const DVec3 e[3] = {v[1] - v[0], v[2] - v[1], v[0] - v[2]};
  // The triangle's plane.
  const DVec3 n = glm::cross(e[0], e[1]);
  if (std::fabs(glm::dot(n, v[0])) > b.radius(n)) return false;
  // The nine edge × box-axis directions.
  for (int i = 0; i < 3; ++i)
    for (int k = 0; k < 3; ++k) {
      DVec3 unit(0.0);
      unit[k] = 1.0;
      const DVec3 a = glm::cross(unit, e[i]);
      if (separated(a, v, b.radius(a))) return false;
    }
  return true;
}

bool sphere_box_overlap(const Vec3& center, float radius, const Box3& box) {
  const DVec3 c(center), lo(box.lo), hi(box.hi);
  double dmin2 = 0.0, dmax2 = 0.0;
  for (int a = 0; a < 3; ++a) {
    const double below = lo[a] - c[a], above = c[a] - hi[a];
    const double d = std::max({below, above, 0.0});
    dmin2 += d * d;
    const double far = std::max(std::fabs(c[a] - lo[a]), std::fabs(hi[a] - c[a]));
    dmax2 += far * far;
  }
  const double r2 = double(radius) * double(radius);
  return dmin2 <= r2 && r2 <= dmax2;
}

bool cone_box_overlap(const ConeFrame& f, const Box3& box) {
  const DVec3 base(f.base), w(f.axis);
  const double k = f.slope, rb = f.base_radius;
  double h = f.height, ra = rb + k * h;
  if (ra < 0.0) {  // the surface ends at the true apex
    h = -rb / k;
    ra = 0.0;
  }
  const DVec3 apex = base + w * h;
  const DBox b(box);
  auto separated_on = [&](DVec3 n) {
    const double len = glm::length(n);
    if (!(len > 0.0)) return false;
    n /= len;
    const double s = glm::length(n - glm::dot(n, w) * w);  // |projection of n off the axis|
    const double pb = glm::dot(n, base), pa = glm::dot(n, apex);
    const double cmin = std::min(pb - rb * s, pa - ra * s), cmax = std::max(pb + rb * s, pa + ra * s);
    const double pc = glm::dot(n, b.c), r = b.radius(n);
    return cmin > pc + r || cmax < pc - r;
  };
  for (int a = 0; a < 3; ++a) {
    DVec3 unit(0.0);
    unit[a] = 1.0;
    if (separated_on(unit) || separated_on(glm::cross(w, unit))) return false;
  }
  if (separated_on(w)) return false;
  // The direction from the nearest axis point to the box centre, off the axis.
  const double z = std::clamp(glm::dot(b.c - base, w), 0.0, h);
  const DVec3 off = b.c - (base + w * z);
  if (separated_on(off - glm::dot(off, w) * w)) return false;
  // A box strictly inside the (convex) solid frustum does not meet its lateral surface.
  bool inside = true;
  for (int corner = 0; corner < 8 && inside; ++corner) {
    const DVec3 p(corner & 1 ? box.hi.x : box.lo.x, corner & 2 ? box.hi.y : box.lo.y,
                  corner & 4 ? box.hi.z : box.lo.z);
    const DVec3 q = p - base;
    const double zc = glm::dot(q, w);
    const double rz = rb + k * zc;
    const DVec3 radial = q - zc * w;
    inside = zc > 0.0 && zc < h && rz > 0.0 && glm::dot(radial, radial) < rz * rz;
  }
  return !inside;
}

bool prim_box_overlap(const PrimitiveSet& prims, uint32_t id, const Box3& box, Assign mode,
                      float pad) {
  if (!box_box_overlap(padded(prims.bounds(id), pad), box)) return false;
  if (mode == Assign::bbox) return true;
  switch (prims.type(id)) {
    case PrimType::sphere: {
      const auto& s = prims.sphere(id);
      return sphere_box_overlap(s.center, s.radius, box);
    }
    case PrimType::triangle: {
      const auto& t = prims.triangle(id);
      return triangle_box_overlap(t.v0, t.v1, t.v2, box);
    }
    case PrimType::polygon:
      if (!box_box_overlap(prims.bounds(id), box)) return false;
      for (const auto& t : prims.polygon_triangles(id))
        if (triangle_box_overlap(t.v0, t.v1, t.v2, box)) return true;
      return false;
    case PrimType::cone:
      return cone_box_overlap(prims.cone(id), box);
  }
  return true;
}

}  // namespace cb
