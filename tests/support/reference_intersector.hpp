// The stability suite's oracle: brute force over the Scene itself, every ray/primitive test in
// double precision on the float ray's exact values, with closed triangle boundaries. It shares
// no kernel with the strategies except the cone test (already computed in double).
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <span>

#include "core/prepared_ray.hpp"
#include "core/ray.hpp"
#include "scene/ray_cone.hpp"
#include "scene/scene.hpp"
#include "scene/triangulate.hpp"

namespace cb::test {

struct RefHit {
  double t = INFINITY;
  uint32_t prim = kNoPrim;
  double cos = 1.0;  // |cos| of the angle between ray and geometric normal (triangles, polygons)
  bool found() const { return prim != kNoPrim; }
};

namespace ref_detail {

inline bool side_ok(Side side, double facing) {  // facing < 0: the ray sees the front
  if (side == Side::both) return facing != 0.0;
  return side == Side::front ? facing < 0.0 : facing > 0.0;
}

// Edge functions in the plane orthogonal to the ray (double); boundary points count as inside.
inline bool triangle(const DVec3& v0, const DVec3& v1, const DVec3& v2, Side side, const DVec3& o,
                     const DVec3& d, double tmin, double tmax, double& t) {
  const DVec3 e1 = v1 - v0, e2 = v2 - v0, n = glm::cross(e1, e2);
  const double dn = glm::dot(d, n);
  if (dn == 0.0 || !side_ok(side, dn)) return false;
  // Barycentric signs from the three sub-volumes: exact sign up to double rounding.
  const DVec3 a = v0 - o, b = v1 - o, c = v2 - o;
  const double u = glm::dot(d, glm::cross(b, c)), v = glm::dot(d, glm::cross(c, a)),
               w = glm::dot(d, glm::cross(a, b));
  if ((u < 0 || v < 0 || w < 0) && (u > 0 || v > 0 || w > 0)) return false;
  t = glm::dot(a, n) / dn;
  return t >= tmin && t <= tmax;
}

inline bool sphere(const DVec3& c, double r, Side side, const DVec3& o, const DVec3& d,
                   double tmin, double tmax, double& t) {
  const DVec3 f = o - c;
  const double a = glm::dot(d, d), b = -glm::dot(f, d);
  const DVec3 l = f + (b / a) * d;
  const double disc = r * r - glm::dot(l, l);
  if (disc < 0.0) return false;
  const double cc = glm::dot(f, f) - r * r;
  const double q = b + std::copysign(std::sqrt(a * disc), b);
  double t0 = q == 0.0 ? 0.0 : cc / q, t1 = q == 0.0 ? 0.0 : q / a;
  if (t0 > t1) std::swap(t0, t1);
  if (side != Side::back && t0 >= tmin && t0 <= tmax) return t = t0, true;
  if (side != Side::front && t1 >= tmin && t1 <= tmax) return t = t1, true;
  return false;
}

}  // namespace ref_detail

// Whether primitive `id` is hit on [tmin, tmax]; the hit distance in `t`.
inline bool reference_test(const Scene& s, uint32_t id, const Ray& ray, double tmin, double tmax,
                           double& t) {
  const DVec3 o(ray.org), d(ray.dir);
  const PrimRef ref = s.prims[id];
  switch (ref.type) {
    case PrimType::sphere: {
      const Sphere& sp = s.spheres[ref.index];
      return ref_detail::sphere(DVec3(sp.center), sp.radius, sp.side, o, d, tmin, tmax, t);
    }
    case PrimType::triangle: {
      const Triangle& tr = s.triangles[ref.index];
      return ref_detail::triangle(DVec3(tr.v[0]), DVec3(tr.v[1]), DVec3(tr.v[2]), tr.side, o, d,
                                  tmin, tmax, t);
    }
    case PrimType::polygon: {
      const Polygon& p = s.polygons[ref.index];
      const std::span<const Vec3> v(s.polygon_vertices.data() + p.first_vertex, p.vertex_count);
      bool found = false;
      for (const auto& k : triangulate_polygon(v)) {
        double tk;
        if (ref_detail::triangle(DVec3(v[k[0]]), DVec3(v[k[1]]), DVec3(v[k[2]]), p.side, o, d,
                                 tmin, found ? t : tmax, tk))
          t = tk, found = true;
      }
      return found;
    }
    case PrimType::cone: {
      float tf;
      const PreparedRay pr(ray);
      if (!intersect_cone(make_cone_frame(s.cones[ref.index]), pr, float(tmin), float(tmax), tf))
        return false;
      t = tf;
      return true;
    }
  }
  return false;
}

// Closest hit (ties to the lower id) on the ray's [tmin, tmax].
inline RefHit reference_closest(const Scene& s, const Ray& ray) {
  RefHit best;
  for (uint32_t id = 0; id < s.prims.size(); ++id) {
    double t;
    if (reference_test(s, id, ray, ray.tmin, std::min<double>(ray.tmax, best.t), t) &&
        (t < best.t || (t == best.t && id < best.prim)))
      best.t = t, best.prim = id;
  }
  if (best.found()) {
    const PrimRef ref = s.prims[best.prim];
    DVec3 n(0.0);
    if (ref.type == PrimType::triangle) {
      const Triangle& tr = s.triangles[ref.index];
      n = glm::cross(DVec3(tr.v[1]) - DVec3(tr.v[0]), DVec3(tr.v[2]) - DVec3(tr.v[0]));
    } else if (ref.type == PrimType::polygon) {
      const Polygon& p = s.polygons[ref.index];
      n = newell_normal({s.polygon_vertices.data() + p.first_vertex, p.vertex_count});
    }
    if (glm::length(n) > 0.0)
      best.cos = std::fabs(glm::dot(glm::normalize(n), glm::normalize(DVec3(ray.dir))));
  }
  return best;
}

}  // namespace cb::test
