// A solution's radiance as a function on the surfaces: the patch a hit lands on, and, unless
// flat shading is asked for, the values interpolated across patches of the same primitive
// (linear over sub-triangles from vertex averages, bilinear between sphere and cone cell
// centres), as radiosity images are displayed. Light patches are not seen: area lights are not
// geometry.
#pragma once

#include <array>
#include <vector>

#include "radiosity/mesh.hpp"
#include "render/diffuse_radiance.hpp"

namespace cb {

class RadianceField : public DiffuseRadiance {
 public:
  // Keeps references to the scene and the mesh; `radiance` has one value per patch.
  RadianceField(const Scene& scene, const Mesh& mesh, std::vector<Vec3> radiance, bool interpolate);

  Vec3 radiance(const SurfacePoint& s, const Hit& hit) const override;
  Vec3 patch_radiance(uint32_t patch) const { return radiance_[patch]; }

 private:
  Vec3 interpolated(const PatchLocation& at, const PrimPatches& where, uint32_t first,
                    bool triangles) const;

  const Scene& scene_;
  const Mesh& mesh_;
  std::vector<Vec3> radiance_;
  bool interpolate_;
  // Sub-triangles: the vertex values their corners interpolate, (i,j), (i+1,j), (i,j+1) for a
  // lower and (i+1,j), (i+1,j+1), (i,j+1) for an upper one.
  std::vector<std::array<uint32_t, 3>> corners_;  // per patch (cells: unused)
  std::vector<Vec3> vertex_values_;
};

}  // namespace cb
