#include "scene/primitive_set.hpp"

#include "core/error.hpp"
#include "scene/triangulate.hpp"

namespace cb {

PrimitiveSet::PrimitiveSet(const Scene& scene) {
  const uint32_t n = uint32_t(scene.prims.size());
  if (n > kIndexMask) throw InputError("scene has more primitives than ids can address");
  code_.resize(n);
  bounds_.resize(n);
  centroids_.resize(n);
  for (uint32_t id = 0; id < n; ++id) {
    const PrimRef ref = scene.prims[id];
    uint32_t index = 0;
    switch (ref.type) {
      case PrimType::sphere: {
        const Sphere& s = scene.spheres[ref.index];
        // A zero radius is a point that the kernel still hits when a ray passes exactly
        // through it; the loaders reject it, and so does this for scenes built in code.
        if (!(s.radius > 0.0f))
          throw InputError("primitive " + std::to_string(id) + ": sphere radius must be > 0");
        index = uint32_t(spheres_.size());
        spheres_.push_back({s.center, s.radius, s.side});
        centroids_[id] = s.center;
        break;
      }
      case PrimType::triangle: {
        const Triangle& t = scene.triangles[ref.index];
        index = uint32_t(triangles_.size());
        // A triangle without area (SPD's teapot has some; the loaders keep them for its
        // counts) is stored as its first vertex three times: the watertight test then forms
        // identical products, all edge functions are exactly 0 and det = 0, so it is never hit.
        // Stored as given, rounding in the shear made det != 0 and rays through a vertex hit it.
        const DVec3 e1 = DVec3(t.v[1]) - DVec3(t.v[0]), e2 = DVec3(t.v[2]) - DVec3(t.v[0]);
        if (glm::cross(e1, e2) == DVec3(0.0))
          triangles_.push_back({t.v[0], t.v[0], t.v[0], t.side});
        else
          triangles_.push_back({t.v[0], t.v[1], t.v[2], t.side});
        centroids_[id] = (t.v[0] + t.v[1] + t.v[2]) / 3.0f;
        break;
      }
      case PrimType::polygon: {
        const Polygon& p = scene.polygons[ref.index];
        std::span<const Vec3> verts(scene.polygon_vertices.data() + p.first_vertex,
                                    p.vertex_count);
        const auto tris = triangulate_polygon(verts);
        if (tris.empty())
          throw InputError("primitive " + std::to_string(id) + ": polygon has zero area");
        index = uint32_t(polygons_.size());
        const uint32_t first = uint32_t(poly_triangles_.size());
        polygons_.push_back({first, uint32_t(tris.size()), uint32_t(poly_nodes_.size())});
        for (uint32_t k = 0; k < tris.size(); ++k) {
          const auto& t = tris[k];
          poly_triangles_.push_back({verts[t[0]], verts[t[1]], verts[t[2]], p.side, k});
        }
        if (tris.size() > kPolygonBvhMinTriangles) {
          const auto nodes = build_polygon_bvh(
              std::span<TriangleData>(poly_triangles_.data() + first, tris.size()));
          poly_nodes_.insert(poly_nodes_.end(), nodes.begin(), nodes.end());
        }
        Vec3 c(0.0f);
        for (const Vec3& v : verts) c += v;
        centroids_[id] = c / float(verts.size());
        break;
      }
      case PrimType::cone: {
        const Cone& c = scene.cones[ref.index];
        // Coincident ends have no axis: the frame would be NaN (the loaders reject them too).
        if (c.base == c.apex)
          throw InputError("primitive " + std::to_string(id) + ": cone base and apex coincide");
        index = uint32_t(cones_.size());
        cones_.push_back(make_cone_frame(c));
        centroids_[id] = (c.base + c.apex) * 0.5f;
        break;
      }
    }
    code_[id] = (uint32_t(ref.type) << kTypeShift) | index;
    bounds_[id] = scene.bounds_of(id);
    scene_bounds_.extend(bounds_[id]);
  }
}

std::size_t PrimitiveSet::bytes() const {
  return code_.size() * sizeof(uint32_t) + bounds_.size() * sizeof(Box3) +
         centroids_.size() * sizeof(Vec3) + spheres_.size() * sizeof(SphereData) +
         triangles_.size() * sizeof(TriangleData) + polygons_.size() * sizeof(PolygonData) +
         poly_triangles_.size() * sizeof(TriangleData) + poly_nodes_.size() * sizeof(PolyNode) +
         cones_.size() * sizeof(ConeFrame);
}

}  // namespace cb
