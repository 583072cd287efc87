// Small scenes for the radiosity tests: squares given by a corner and two edges (front toward
// u × v), a closed box seen from inside, and the strategies they are traced through.
#pragma once

#include <memory>
#include <string>

#include "accel/registry.hpp"
#include "radiosity/mesh.hpp"
#include "scene/primitive_set.hpp"
#include "scene/scene.hpp"

namespace cb::test {

inline uint32_t add_square(Scene& s, Vec3 corner, Vec3 u, Vec3 v, uint32_t material,
                           Side side = Side::front) {
  const Vec3 verts[4] = {corner, corner + u, corner + u + v, corner + v};
  return s.add_polygon(verts, 4, material, side);
}

inline uint32_t diffuse_material(Scene& s, float kd, Vec3 color = Vec3(1.0f),
                                 Vec3 emission = Vec3(0.0f)) {
  Material m;
  m.kd = kd;
  m.color = color;
  m.emission = emission;
  return s.add_material(m);
}

// The six faces of the box [0, size]³, each facing inward.
inline void add_closed_box(Scene& s, uint32_t material, float size = 1.0f) {
  const Vec3 x(size, 0, 0), y(0, size, 0), z(0, 0, size), o(0.0f);
  add_square(s, o, x, y, material);          // floor z = 0, facing +z
  add_square(s, o + z, y, x, material);      // ceiling, facing -z
  add_square(s, o, z, x, material);          // y = 0, facing +y
  add_square(s, o + y, x, z, material);      // y = size, facing -y
  add_square(s, o, y, z, material);          // x = 0, facing +x
  add_square(s, o + x, z, y, material);      // x = size, facing -x
}

// Mesh options by target patch area, or by target patch count.
inline MeshOptions by_area(float area) {
  MeshOptions o;
  o.patch_area = area;
  return o;
}
inline MeshOptions by_count(uint32_t patches) {
  MeshOptions o;
  o.patches = patches;
  return o;
}

// A scene's primitives and a strategy on them, kept together.
struct Traced {
  explicit Traced(const Scene& scene, const std::string& accel = "brute")
      : prims(scene), strategy(make_strategy(accel, nlohmann::json::object(), prims)) {}
  PrimitiveSet prims;
  std::unique_ptr<Strategy> strategy;
};

}  // namespace cb::test
