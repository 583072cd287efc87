#include "render/surface.hpp"

#include <span>
#include <string>

#include "core/error.hpp"
#include "scene/triangulate.hpp"

namespace cb {

namespace {

Vec3 unit_or(Vec3 v, Vec3 fallback) {
  const float len = glm::length(v);
  return len > 0.0f && std::isfinite(len) ? v / len : fallback;
}

}  // namespace

SurfaceGeometry::SurfaceGeometry(const Scene& scene) : scene_(scene) {
  for (uint32_t id = 0; id < scene.prims.size(); ++id)
    if (scene.material_of(id) >= scene.materials.size())
      throw InputError("primitive " + std::to_string(id) + ": material " +
                       std::to_string(scene.material_of(id)) + " does not exist (scene has " +
                       std::to_string(scene.materials.size()) + ")");
  polygon_normals_.reserve(scene.polygons.size());
  polygon_first_triangle_.reserve(scene.polygons.size());
  for (const Polygon& p : scene.polygons) {
    const std::span<const Vec3> verts(scene.polygon_vertices.data() + p.first_vertex,
                                      p.vertex_count);
    // The same triangulation PrimitiveSet intersects, so Hit::sub names the same triangle.
    const auto tris = triangulate_polygon(verts);
    if (tris.empty())
      throw InputError("polygon " + std::to_string(polygon_normals_.size()) + ": zero area");
    polygon_first_triangle_.push_back(uint32_t(polygon_triangles_.size()));
    for (const auto& t : tris)
      polygon_triangles_.push_back({p.first_vertex + t[0], p.first_vertex + t[1],
                                    p.first_vertex + t[2]});
    polygon_normals_.push_back(Vec3(glm::normalize(newell_normal(verts))));
  }
  cones_.reserve(scene.cones.size());
  for (const Cone& c : scene.cones) cones_.push_back(make_cone_frame(c));
}

// Barycentric interpolation of the hit point. pbrt-v4 bounds its error per axis by
// gamma(7)·Σ|b_i·v_i|; that is exactly zero in a coordinate all vertices share with zero (a
// floor at y = 0), and tiny in one much smaller than the others, where pbrt's kernel stays safe
// only by demanding t > its own error bound. Our watertight kernel accepts any t >= tmin, so
// its rounding of t (at the scale of the vertex coordinates) must be covered here: the bound
// uses each vertex's largest coordinate on every axis, gamma(7)·Σ|b_i|·max|v_i|.
void SurfaceGeometry::triangle_point(const Vec3& v0, const Vec3& v1, const Vec3& v2,
                                     const Hit& hit, SurfacePoint& s) const {
  const float b1 = hit.u, b2 = hit.v, b0 = 1.0f - b1 - b2;
  s.p = b0 * v0 + b1 * v1 + b2 * v2;
  s.err = Vec3(gamma_bound(7) * (std::fabs(b0) * max_component(glm::abs(v0)) +
                                 std::fabs(b1) * max_component(glm::abs(v1)) +
                                 std::fabs(b2) * max_component(glm::abs(v2))));
}

SurfacePoint SurfaceGeometry::at(const Ray& ray, const Hit& hit) const {
  SurfacePoint s;
  s.prim = hit.prim;
  s.material = scene_.material_of(hit.prim);
  const PrimRef ref = scene_.prims[hit.prim];
  const Vec3 back_of_ray = -ray.dir;  // a normal for degenerate geometry: faces the ray
  bool smooth = false;
  switch (ref.type) {
    case PrimType::triangle: {
      const Triangle& t = scene_.triangles[ref.index];
      triangle_point(t.v[0], t.v[1], t.v[2], hit, s);
      s.ng = unit_or(glm::cross(t.v[1] - t.v[0], t.v[2] - t.v[0]), back_of_ray);
      if (t.has_normals) {
        const float b1 = hit.u, b2 = hit.v, b0 = 1.0f - b1 - b2;
        s.ns = unit_or(b0 * t.n[0] + b1 * t.n[1] + b2 * t.n[2], s.ng);
        smooth = true;
      }
      break;
    }
    case PrimType::polygon: {
      const auto& tri = polygon_triangles_[polygon_first_triangle_[ref.index] + hit.sub];
      const auto& pv = scene_.polygon_vertices;
      triangle_point(pv[tri[0]], pv[tri[1]], pv[tri[2]], hit, s);
      s.ng = polygon_normals_[ref.index];
      break;
    }
    case PrimType::sphere: {
      // Reproject onto the sphere: the error no longer depends on the ray parameter's. The
      // local offset q carries gamma(5)·|q| (pbrt-v4, "Spheres"); adding the centre back
      // rounds once more, covered by gamma(5)·|p|.
      const Sphere& sp = scene_.spheres[ref.index];
      Vec3 q = (ray.org + hit.t * ray.dir) - sp.center;
      const float len = glm::length(q);
      if (len > 0.0f) q *= sp.radius / len;
      s.p = sp.center + q;
      s.err = gamma_bound(5) * (glm::abs(q) + glm::abs(s.p));
      s.ng = unit_or(q, back_of_ray);
      if (sp.side == Side::back) s.ng = -s.ng;
      break;
    }
    case PrimType::cone: {
      // Reproject in double onto the cone at the hit's height; rounding to float then bounds
      // the error. The bound is isotropic because the cone frame mixes components.
      const ConeFrame& f = cones_[ref.index];
      const DVec3 w(f.axis), base(f.base);
      const DVec3 q = DVec3(ray.org) + double(hit.t) * DVec3(ray.dir) - base;
      const double z = std::clamp(glm::dot(q, w), 0.0, double(f.height));
      DVec3 perp = q - glm::dot(q, w) * w;
      const double len = glm::length(perp);
      const double radius = double(f.base_radius) + double(f.slope) * z;
      if (len > 0.0) perp *= radius / len;
      const DVec3 pd = base + z * w + perp;
      s.p = Vec3(pd);
      s.err = Vec3(gamma_bound(5) *
                   (max_component(glm::abs(s.p)) + max_component(glm::abs(f.base)) + f.height));
      s.ng = unit_or(Vec3(cone_normal(f, pd)), back_of_ray);
      if (f.side == Side::back) s.ng = -s.ng;
      break;
    }
  }
  s.nf = glm::dot(s.ng, ray.dir) > 0.0f ? -s.ng : s.ng;
  if (!smooth) {
    s.ns = s.nf;
  } else if (glm::dot(s.ns, s.nf) < 0.0f) {
    // An interpolated normal on the far side of the surface from the viewer (SPD teapot
    // singularities) is turned back to the viewer's side.
    s.ns = -s.ns;
  }
  return s;
}

}  // namespace cb
