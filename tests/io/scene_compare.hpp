// Bit-exact scene comparison for the round-trip tests: everything (JSON) or only what NFF
// can express (Fields::nff).
#pragma once

#include <gtest/gtest.h>

#include <cstring>

#include "scene/scene.hpp"

namespace cb::test {

enum class Fields { nff, all };

inline bool same_bits(Vec3 a, Vec3 b) { return std::memcmp(&a, &b, sizeof a) == 0; }
inline bool same_bits(float a, float b) { return std::memcmp(&a, &b, sizeof a) == 0; }

inline void expect_same_scene(const Scene& a, const Scene& b, Fields fields) {
  ASSERT_EQ(a.prims.size(), b.prims.size());
  ASSERT_EQ(a.spheres.size(), b.spheres.size());
  ASSERT_EQ(a.polygons.size(), b.polygons.size());
  ASSERT_EQ(a.triangles.size(), b.triangles.size());
  ASSERT_EQ(a.cones.size(), b.cones.size());
  for (std::size_t i = 0; i < a.prims.size(); ++i) {
    EXPECT_EQ(a.prims[i].type, b.prims[i].type) << i;
    EXPECT_EQ(a.prims[i].index, b.prims[i].index) << i;
    EXPECT_EQ(a.side_of(uint32_t(i)), b.side_of(uint32_t(i))) << i;
    EXPECT_EQ(a.material_of(uint32_t(i)), b.material_of(uint32_t(i))) << i;
  }
  for (std::size_t i = 0; i < a.spheres.size(); ++i) {
    EXPECT_TRUE(same_bits(a.spheres[i].center, b.spheres[i].center)) << i;
    EXPECT_TRUE(same_bits(a.spheres[i].radius, b.spheres[i].radius)) << i;
  }
  for (std::size_t i = 0; i < a.cones.size(); ++i) {
    EXPECT_TRUE(same_bits(a.cones[i].base, b.cones[i].base)) << i;
    EXPECT_TRUE(same_bits(a.cones[i].apex, b.cones[i].apex)) << i;
    EXPECT_TRUE(same_bits(a.cones[i].base_radius, b.cones[i].base_radius)) << i;
    EXPECT_TRUE(same_bits(a.cones[i].apex_radius, b.cones[i].apex_radius)) << i;
  }
  for (std::size_t i = 0; i < a.polygons.size(); ++i) {
    EXPECT_EQ(a.polygons[i].first_vertex, b.polygons[i].first_vertex) << i;
    EXPECT_EQ(a.polygons[i].vertex_count, b.polygons[i].vertex_count) << i;
  }
  ASSERT_EQ(a.polygon_vertices.size(), b.polygon_vertices.size());
  EXPECT_EQ(std::memcmp(a.polygon_vertices.data(), b.polygon_vertices.data(),
                        a.polygon_vertices.size() * sizeof(Vec3)),
            0);
  for (std::size_t i = 0; i < a.triangles.size(); ++i) {
    EXPECT_EQ(a.triangles[i].has_normals, b.triangles[i].has_normals) << i;
    for (int k = 0; k < 3; ++k) {
      EXPECT_TRUE(same_bits(a.triangles[i].v[k], b.triangles[i].v[k])) << i;
      if (a.triangles[i].has_normals) {
        EXPECT_TRUE(same_bits(a.triangles[i].n[k], b.triangles[i].n[k])) << i;
      }
    }
  }
  ASSERT_EQ(a.materials.size(), b.materials.size());
  for (std::size_t i = 0; i < a.materials.size(); ++i) {
    const Material &x = a.materials[i], &y = b.materials[i];
    EXPECT_TRUE(same_bits(x.color, y.color)) << i;
    for (auto f : {&Material::ka, &Material::kd, &Material::ks, &Material::shine, &Material::kt,
                   &Material::ior})
      EXPECT_TRUE(same_bits(x.*f, y.*f)) << i;
    if (fields == Fields::all) {
      EXPECT_EQ(x.name, y.name);
      EXPECT_TRUE(same_bits(x.glossy_exponent, y.glossy_exponent));
      EXPECT_TRUE(same_bits(x.translucency_exponent, y.translucency_exponent));
      EXPECT_TRUE(same_bits(x.emission, y.emission));
      EXPECT_EQ(x.reflection_map, y.reflection_map);
      EXPECT_EQ(x.raytrace, y.raytrace);
    }
  }
  ASSERT_EQ(a.lights.size(), b.lights.size());
  for (std::size_t i = 0; i < a.lights.size(); ++i) {
    EXPECT_TRUE(same_bits(a.lights[i].position, b.lights[i].position));
    EXPECT_TRUE(same_bits(a.lights[i].color, b.lights[i].color));
    if (fields == Fields::all) {
      EXPECT_TRUE(same_bits(a.lights[i].attenuation, b.lights[i].attenuation));
    }
  }
  EXPECT_TRUE(same_bits(a.ambient, b.ambient));
  EXPECT_TRUE(same_bits(a.background, b.background));
  const Camera &c = a.camera, &d = b.camera;
  EXPECT_TRUE(same_bits(c.from, d.from));
  EXPECT_TRUE(same_bits(c.at, d.at));
  EXPECT_TRUE(same_bits(c.up, d.up));
  EXPECT_TRUE(same_bits(c.fov_deg, d.fov_deg));
  EXPECT_TRUE(same_bits(c.hither, d.hither));
  EXPECT_EQ(c.width, d.width);
  EXPECT_EQ(c.height, d.height);
  if (fields == Fields::nff) return;
  EXPECT_TRUE(same_bits(c.aperture, d.aperture));
  EXPECT_TRUE(same_bits(c.focal_distance, d.focal_distance));
  EXPECT_EQ(a.environment_map, b.environment_map);
  ASSERT_EQ(a.area_lights.size(), b.area_lights.size());
  for (std::size_t i = 0; i < a.area_lights.size(); ++i) {
    const AreaLight &x = a.area_lights[i], &y = b.area_lights[i];
    EXPECT_EQ(x.shape, y.shape);
    EXPECT_TRUE(same_bits(x.position, y.position));
    EXPECT_TRUE(same_bits(x.color, y.color));
    EXPECT_EQ(x.samples, y.samples);
    if (x.shape == AreaShape::rectangle) {
      EXPECT_TRUE(same_bits(x.u, y.u));
      EXPECT_TRUE(same_bits(x.v, y.v));
    } else {
      EXPECT_TRUE(same_bits(x.radius, y.radius));
      if (x.shape == AreaShape::disk) {
        EXPECT_TRUE(same_bits(x.normal, y.normal));
      }
    }
  }
  ASSERT_EQ(a.motions.size(), b.motions.size());
  for (std::size_t i = 0; i < a.motions.size(); ++i) {
    EXPECT_EQ(a.motions[i].prim, b.motions[i].prim);
    EXPECT_TRUE(same_bits(a.motions[i].velocity, b.motions[i].velocity));
  }
}

}  // namespace cb::test
