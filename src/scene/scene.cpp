#include "scene/scene.hpp"

#include <cmath>
#include <utility>

namespace cb {

const char* prim_type_name(PrimType t) {
  switch (t) {
    case PrimType::sphere: return "sphere";
    case PrimType::polygon: return "polygon";
    case PrimType::triangle: return "triangle";
    case PrimType::cone: return "cone";
  }
  return "?";
}

uint32_t Scene::add(const Sphere& s) {
  spheres.push_back(s);
  prims.push_back({PrimType::sphere, uint32_t(spheres.size() - 1)});
  return uint32_t(prims.size() - 1);
}

uint32_t Scene::add(const Triangle& t) {
  triangles.push_back(t);
  prims.push_back({PrimType::triangle, uint32_t(triangles.size() - 1)});
  return uint32_t(prims.size() - 1);
}

uint32_t Scene::add(const Cone& c) {
  cones.push_back(c);
  prims.push_back({PrimType::cone, uint32_t(cones.size() - 1)});
  return uint32_t(prims.size() - 1);
}

uint32_t Scene::add_polygon(const Vec3* vertices, uint32_t count, uint32_t material, Side side) {
  Polygon p;
  p.first_vertex = uint32_t(polygon_vertices.size());
  p.vertex_count = count;
  p.material = material;
  p.side = side;
  polygon_vertices.insert(polygon_vertices.end(), vertices, vertices + count);
  polygons.push_back(p);
  prims.push_back({PrimType::polygon, uint32_t(polygons.size() - 1)});
  return uint32_t(prims.size() - 1);
}

uint32_t Scene::add_material(const Material& m) {
  materials.push_back(m);
  return uint32_t(materials.size() - 1);
}

std::size_t Scene::count(PrimType t) const {
  switch (t) {
    case PrimType::sphere: return spheres.size();
    case PrimType::polygon: return polygons.size();
    case PrimType::triangle: return triangles.size();
    case PrimType::cone: return cones.size();
  }
  return 0;
}

uint32_t Scene::material_of(uint32_t prim) const {
  const PrimRef r = prims[prim];
  switch (r.type) {
    case PrimType::sphere: return spheres[r.index].material;
    case PrimType::polygon: return polygons[r.index].material;
    case PrimType::triangle: return triangles[r.index].material;
    case PrimType::cone: return cones[r.index].material;
  }
  return 0;
}

Side Scene::side_of(uint32_t prim) const {
  const PrimRef r = prims[prim];
  switch (r.type) {
    case PrimType::sphere: return spheres[r.index].side;
    case PrimType::polygon: return polygons[r.index].side;
    case PrimType::triangle: return triangles[r.index].side;
    case PrimType::cone: return cones[r.index].side;
  }
  return Side::front;
}

namespace {

// Extends `b` by the float box that surely contains the real box centre ± half (per axis),
// computed in double: lo and hi are widened by 2^-50 of |centre| + |half|, beyond their double
// rounding error, and then rounded outward. Rounding to nearest in float is not enough: a sphere
// of radius 0.17 at x = -3.3e7 (float spacing 4) got a box of zero width at its centre, and rays
// that hit the sphere missed its box (fuzz_nff). The result is the tightest float box except for
// a coordinate within that margin of a float.
void extend_outward(Box3& b, const DVec3& centre, const DVec3& half) {
  Vec3 lo, hi;
  for (int a = 0; a < 3; ++a) {
    const double margin = (std::fabs(centre[a]) + std::fabs(half[a])) * 0x1p-50;
    const double l = centre[a] - half[a] - margin, h = centre[a] + half[a] + margin;
    lo[a] = float(l), hi[a] = float(h);
    if (double(lo[a]) > l) lo[a] = std::nextafter(lo[a], -kInf);
    if (double(hi[a]) < h) hi[a] = std::nextafter(hi[a], kInf);
  }
  b.extend(lo);
  b.extend(hi);
}

}  // namespace

Box3 Scene::bounds_of(uint32_t prim) const {
  const PrimRef r = prims[prim];
  Box3 b;
  switch (r.type) {
    case PrimType::sphere: {
      const Sphere& s = spheres[r.index];
      extend_outward(b, DVec3(s.center), DVec3(double(s.radius)));
      break;
    }
    case PrimType::polygon: {
      const Polygon& p = polygons[r.index];
      for (uint32_t i = 0; i < p.vertex_count; ++i) b.extend(polygon_vertices[p.first_vertex + i]);
      break;
    }
    case PrimType::triangle:
      for (const Vec3& v : triangles[r.index].v) b.extend(v);
      break;
    case PrimType::cone: {
      // A disc of radius r around axis point c with unit axis w spans c ± r·sqrt(1 - w_i²).
      const Cone& c = cones[r.index];
      const DVec3 w = glm::normalize(DVec3(c.apex) - DVec3(c.base));
      const DVec3 e = glm::sqrt(glm::max(DVec3(0.0), DVec3(1.0) - w * w));
      for (const auto& [end, radius] : {std::pair{c.base, c.base_radius}, std::pair{c.apex, c.apex_radius}})
        extend_outward(b, DVec3(end), e * double(radius));
      break;
    }
  }
  return b;
}

Box3 Scene::bounds() const {
  Box3 b;
  for (uint32_t i = 0; i < prims.size(); ++i) b.extend(bounds_of(i));
  return b;
}

}  // namespace cb
