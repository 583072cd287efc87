// Test helpers for generated scenes: a bit-exact fingerprint of everything a scene holds (for
// determinism and golden checks) and a field-by-field comparison with a scene loaded from an
// SPD file, within the file's 6 printed significant digits.
#pragma once

#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <string>

#include "scene/scene.hpp"

namespace cb::test {

// FNV-1a over the bit patterns of every field that describes the scene.
class Fingerprint {
 public:
  explicit Fingerprint(const Scene& s) {
    add(s.name);
    add(s.background), add(s.ambient);
    add(s.camera.from), add(s.camera.at), add(s.camera.up), add(s.camera.fov_deg),
        add(s.camera.hither), add(uint64_t(s.camera.width)), add(uint64_t(s.camera.height));
    for (const Material& m : s.materials) {
      add(m.color), add(m.ka), add(m.kd), add(m.ks), add(m.shine), add(m.kt), add(m.ior);
    }
    for (const PointLight& l : s.lights) add(l.position), add(l.color), add(l.attenuation);
    for (const Sphere& p : s.spheres) add(p.center), add(p.radius), add(p.material, p.side);
    for (const Polygon& p : s.polygons) {
      add(uint64_t(p.first_vertex)), add(uint64_t(p.vertex_count)), add(p.material, p.side);
    }
    for (const Vec3& v : s.polygon_vertices) add(v);
    for (const Triangle& t : s.triangles) {
      for (int k = 0; k < 3; ++k) add(t.v[k]), add(t.n[k]);
      add(uint64_t(t.has_normals)), add(t.material, t.side);
    }
    for (const Cone& c : s.cones) {
      add(c.base), add(c.apex), add(c.base_radius), add(c.apex_radius), add(c.material, c.side);
    }
    for (const PrimRef& r : s.prims) add(uint64_t(r.type) << 32 | r.index);
  }
  uint64_t value() const { return h_; }

 private:
  void add(uint64_t v) {
    for (int i = 0; i < 8; ++i) h_ = (h_ ^ ((v >> (8 * i)) & 0xff)) * 0x100000001b3ull;
  }
  void add(float f) { add(uint64_t(std::bit_cast<uint32_t>(f))); }
  void add(Vec3 v) { add(v.x), add(v.y), add(v.z); }
  void add(uint32_t material, Side side) { add(uint64_t(material) << 8 | uint64_t(side)); }
  void add(const std::string& s) {
    for (char c : s) add(uint64_t(uint8_t(c)));
  }
  uint64_t h_ = 0xcbf29ce484222325ull;
};

// |a - b| within what printing b with %g's 6 significant digits can lose.
inline bool close_printed(float a, float b) {
  return std::fabs(double(a) - double(b)) <= 1e-5 * std::fabs(double(b)) + 1e-6;
}
inline bool close_printed(Vec3 a, Vec3 b) {
  return close_printed(a.x, b.x) && close_printed(a.y, b.y) && close_printed(a.z, b.z);
}

// dir/GEN-sN.nff (snprintf: GCC 12 warns falsely on chained std::string +).
inline std::filesystem::path spd_file(const std::filesystem::path& dir, const char* gen, int s) {
  char name[64];
  std::snprintf(name, sizeof name, "%s-s%d.nff", gen, s);
  return dir / name;
}

inline std::string text(Vec3 v) {
  char buf[96];
  std::snprintf(buf, sizeof buf, "(%.9g, %.9g, %.9g)", v.x, v.y, v.z);
  return buf;
}

// Everything the NFF file says must agree: counts, view, background, lights, ambient, per
// primitive its material's fields, its sidedness and its geometry (in the same order).
inline void expect_matches_file(const Scene& gen, const Scene& file) {
  ASSERT_EQ(gen.spheres.size(), file.spheres.size());
  ASSERT_EQ(gen.polygons.size(), file.polygons.size());
  ASSERT_EQ(gen.triangles.size(), file.triangles.size());
  ASSERT_EQ(gen.cones.size(), file.cones.size());
  ASSERT_EQ(gen.polygon_vertices.size(), file.polygon_vertices.size());
  ASSERT_EQ(gen.prims.size(), file.prims.size());
  for (std::size_t i = 0; i < gen.prims.size(); ++i) {
    ASSERT_EQ(gen.prims[i].type, file.prims[i].type) << "primitive " << i;
    ASSERT_EQ(gen.prims[i].index, file.prims[i].index) << "primitive " << i;
  }
  EXPECT_TRUE(close_printed(gen.camera.from, file.camera.from)) << text(gen.camera.from);
  EXPECT_TRUE(close_printed(gen.camera.at, file.camera.at)) << text(gen.camera.at);
  EXPECT_TRUE(close_printed(gen.camera.up, file.camera.up)) << text(gen.camera.up);
  EXPECT_EQ(gen.camera.fov_deg, file.camera.fov_deg);
  EXPECT_EQ(gen.camera.hither, file.camera.hither);
  EXPECT_EQ(gen.camera.width, file.camera.width);
  EXPECT_EQ(gen.camera.height, file.camera.height);
  EXPECT_TRUE(close_printed(gen.background, file.background));
  EXPECT_EQ(gen.ambient, file.ambient);
  ASSERT_EQ(gen.lights.size(), file.lights.size());
  for (std::size_t i = 0; i < gen.lights.size(); ++i) {
    EXPECT_TRUE(close_printed(gen.lights[i].position, file.lights[i].position)) << "light " << i;
    EXPECT_EQ(gen.lights[i].color, file.lights[i].color) << "light " << i;
    EXPECT_EQ(gen.lights[i].attenuation, file.lights[i].attenuation) << "light " << i;
  }
  std::size_t bad = 0;
  for (uint32_t i = 0; i < gen.prims.size() && bad < 5; ++i) {
    const Material &a = gen.materials[gen.material_of(i)], &b = file.materials[file.material_of(i)];
    const bool same_material = close_printed(a.color, b.color) && a.ka == b.ka &&
                               close_printed(a.kd, b.kd) && close_printed(a.ks, b.ks) &&
                               close_printed(a.shine, b.shine) && close_printed(a.kt, b.kt) &&
                               close_printed(a.ior, b.ior);
    bool same_geometry = gen.side_of(i) == file.side_of(i);
    const uint32_t k = gen.prims[i].index;
    switch (gen.prims[i].type) {
      case PrimType::sphere:
        same_geometry = same_geometry &&
                        close_printed(gen.spheres[k].center, file.spheres[k].center) &&
                        close_printed(gen.spheres[k].radius, file.spheres[k].radius);
        break;
      case PrimType::polygon: {
        const Polygon &p = gen.polygons[k], &q = file.polygons[k];
        same_geometry = same_geometry && p.vertex_count == q.vertex_count;
        for (uint32_t v = 0; same_geometry && v < p.vertex_count; ++v)
          same_geometry = close_printed(gen.polygon_vertices[p.first_vertex + v],
                                        file.polygon_vertices[q.first_vertex + v]);
        break;
      }
      case PrimType::triangle:
        for (int v = 0; v < 3; ++v)
          same_geometry =
              same_geometry && close_printed(gen.triangles[k].v[v], file.triangles[k].v[v]);
        break;
      case PrimType::cone:
        same_geometry = false;  // no generator that matches an SPD file makes cones
        break;
    }
    if (!same_material || !same_geometry) {
      ++bad;
      ADD_FAILURE() << "primitive " << i << (same_material ? "" : ": material differs")
                    << (same_geometry ? "" : ": geometry or side differs");
    }
  }
}

}  // namespace cb::test
