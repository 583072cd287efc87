// The surface at a ray hit: the point with a bound on its floating-point error (pbrt-v4's
// error-bound idea, so secondary rays can leave without self-intersection), the geometric and
// shading normals, and the material. Precomputes what the renderer needs per primitive type
// (polygon triangulations and Newell normals, cone frames) once per scene.
#pragma once

#include <array>
#include <vector>

#include "core/ray.hpp"
#include "scene/ray_cone.hpp"
#include "scene/scene.hpp"

namespace cb {

struct SurfacePoint {
  Vec3 p{0.0f};    // hit point, within `err` of the exact surface point (per component)
  Vec3 err{0.0f};
  // Unit geometric normal in the primitive's own orientation: the front (counter-clockwise)
  // side of triangles and polygons, outward on spheres and cones, inward on those that show
  // only their inside (Side::back). Decides entering / leaving a medium.
  Vec3 ng{0.0f, 0.0f, 1.0f};
  Vec3 nf{0.0f, 0.0f, 1.0f};  // ng turned toward the incoming ray: the side the ray is on
  Vec3 ns{0.0f, 0.0f, 1.0f};  // unit shading normal, on nf's side of the surface
  uint32_t material = 0;
  uint32_t prim = kNoPrim;
};

class SurfaceGeometry {
 public:
  // Throws InputError for a polygon without area (as PrimitiveSet does) and for a primitive
  // whose material index is out of range.
  explicit SurfaceGeometry(const Scene& scene);

  // The surface where `ray` hit (`hit` from a strategy's intersect on this scene).
  SurfacePoint at(const Ray& ray, const Hit& hit) const;

 private:
  void triangle_point(const Vec3& v0, const Vec3& v1, const Vec3& v2, const Hit& hit,
                      SurfacePoint& s) const;

  const Scene& scene_;
  std::vector<Vec3> polygon_normals_;                 // unit Newell normals
  std::vector<uint32_t> polygon_first_triangle_;      // per polygon, into polygon_triangles_
  std::vector<std::array<uint32_t, 3>> polygon_triangles_;  // indices into polygon_vertices
  std::vector<ConeFrame> cones_;
};

}  // namespace cb
