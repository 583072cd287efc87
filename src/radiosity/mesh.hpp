// Meshing for radiosity: every surface of the scene becomes patches of about one target area
// (triangles and polygon triangulations subdivided n × n, spheres and cones cut into cells of
// their two surface parameters), each side a surface shows getting its own patches; area
// lights become emitting patches that receive nothing. The mesh is a pure function of the
// scene and the options, so a saved solution is matched to it again by re-meshing.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "radiosity/patch.hpp"
#include "scene/scene.hpp"

namespace cb {

struct MeshOptions {
  uint32_t patches = 400;      // target patch count; the target area is the surface area / this
  float patch_area = 0.0f;     // > 0: the target area itself (then `patches` is unused)
  uint32_t max_patches = 200000;  // a mesh past this is refused before it is allocated
  uint32_t min_sphere_bands = 4;  // spheres: at least this many bands and twice as many sectors
  uint32_t min_sectors = 8;       // cones and disks: at least this many azimuth steps
};

// Throws UsageError for options out of range (no target, non-finite area, zero caps).
void check_mesh_options(const MeshOptions& o);
nlohmann::json to_json(const MeshOptions& o);

// Where one primitive's patches are: per side (0 front, 1 back) the first patch or kNone, and
// the grid: triangles and polygons n × n sub-triangles per triangle of the triangulation;
// spheres n bands (in z) by m sectors; cones n steps in height by m sectors.
struct PrimPatches {
  static constexpr uint32_t kNone = 0xffffffffu;
  std::array<uint32_t, 2> first{kNone, kNone};
  uint32_t n = 1, m = 1;
  uint32_t triangles = 1;  // polygons: triangles in the triangulation
};

// A point's place in its primitive's grid: the patch, and continuous grid coordinates for
// interpolation (sub-triangles: the point's barycentric coordinates in its base triangle,
// times n; cells: cell coordinates, centres at half-integers).
struct PatchLocation {
  uint32_t patch = PrimPatches::kNone;
  uint32_t base = 0;  // polygons: the triangle of the triangulation
  float gx = 0.0f, gy = 0.0f;
};

struct Mesh {
  std::vector<Patch> patches;      // the surfaces' patches, then the area lights'
  std::vector<PrimPatches> prims;  // per scene primitive
  std::vector<std::array<uint32_t, 3>> polygon_triangles;  // into Scene::polygon_vertices
  std::vector<uint32_t> polygon_first_triangle;            // per polygon
  uint32_t light_patches_begin = 0;
  float target_area = 0.0f;
  double surface_area = 0.0;  // of the scene's surfaces, each side shown counted once

  // The patch of primitive `prim` on side `back` holding point `p`; `u`, `v`, `sub` are the
  // hit's barycentrics and polygon triangle (Hit::u, v, sub) for triangles and polygons.
  PatchLocation locate(const Scene& scene, uint32_t prim, bool back, Vec3 p, float u, float v,
                       uint32_t sub) const;
};

// Throws InputError when the mesh would pass options.max_patches (naming the count and the
// flag to change) and for a primitive without area.
Mesh mesh_scene(const Scene& scene, const MeshOptions& options);

// Index of sub-triangle (i, j, upper) in an n × n grid: rows j = 0..n-1, each with the lower
// triangles i = 0..n-1-j at even and the upper ones i = 0..n-2-j at odd offsets.
inline uint32_t sub_triangle_index(uint32_t n, uint32_t i, uint32_t j, bool upper) {
  return j * (2 * n - j) + 2 * i + (upper ? 1u : 0u);
}

}  // namespace cb
