// NFF writer: parse -> write -> parse gives bit-identical geometry, materials, lights and
// camera (SPD files and a hand-made scene), and the header lists what NFF cannot express.
#include <gtest/gtest.h>

#include <cstring>

#include "io/nff.hpp"
#include "io/scene_io.hpp"
#include "test_support.hpp"

namespace cb {
namespace {

bool same_bits(Vec3 a, Vec3 b) { return std::memcmp(&a, &b, sizeof a) == 0; }
bool same_bits(float a, float b) { return std::memcmp(&a, &b, sizeof a) == 0; }

// Everything NFF expresses, compared bit for bit.
void expect_same_nff_content(const Scene& a, const Scene& b) {
  ASSERT_EQ(a.prims.size(), b.prims.size());
  ASSERT_EQ(a.spheres.size(), b.spheres.size());
  ASSERT_EQ(a.polygons.size(), b.polygons.size());
  ASSERT_EQ(a.triangles.size(), b.triangles.size());
  ASSERT_EQ(a.cones.size(), b.cones.size());
  for (std::size_t i = 0; i < a.prims.size(); ++i) {
    EXPECT_EQ(a.prims[i].type, b.prims[i].type);
    EXPECT_EQ(a.prims[i].index, b.prims[i].index);
    EXPECT_EQ(a.side_of(uint32_t(i)), b.side_of(uint32_t(i)));
    EXPECT_EQ(a.material_of(uint32_t(i)), b.material_of(uint32_t(i)));
  }
  for (std::size_t i = 0; i < a.spheres.size(); ++i) {
    EXPECT_TRUE(same_bits(a.spheres[i].center, b.spheres[i].center));
    EXPECT_TRUE(same_bits(a.spheres[i].radius, b.spheres[i].radius));
  }
  for (std::size_t i = 0; i < a.cones.size(); ++i) {
    EXPECT_TRUE(same_bits(a.cones[i].base, b.cones[i].base));
    EXPECT_TRUE(same_bits(a.cones[i].apex, b.cones[i].apex));
    EXPECT_TRUE(same_bits(a.cones[i].base_radius, b.cones[i].base_radius));
    EXPECT_TRUE(same_bits(a.cones[i].apex_radius, b.cones[i].apex_radius));
  }
  for (std::size_t i = 0; i < a.polygons.size(); ++i) {
    EXPECT_EQ(a.polygons[i].first_vertex, b.polygons[i].first_vertex);
    EXPECT_EQ(a.polygons[i].vertex_count, b.polygons[i].vertex_count);
  }
  ASSERT_EQ(a.polygon_vertices.size(), b.polygon_vertices.size());
  EXPECT_EQ(std::memcmp(a.polygon_vertices.data(), b.polygon_vertices.data(),
                        a.polygon_vertices.size() * sizeof(Vec3)), 0);
  for (std::size_t i = 0; i < a.triangles.size(); ++i) {
    EXPECT_EQ(a.triangles[i].has_normals, b.triangles[i].has_normals);
    for (int k = 0; k < 3; ++k) {
      EXPECT_TRUE(same_bits(a.triangles[i].v[k], b.triangles[i].v[k]));
      EXPECT_TRUE(same_bits(a.triangles[i].n[k], b.triangles[i].n[k]));
    }
  }
  ASSERT_EQ(a.materials.size(), b.materials.size());
  for (std::size_t i = 0; i < a.materials.size(); ++i) {
    const Material &x = a.materials[i], &y = b.materials[i];
    EXPECT_TRUE(same_bits(x.color, y.color));
    for (auto f : {&Material::ka, &Material::kd, &Material::ks, &Material::shine, &Material::kt,
                   &Material::ior})
      EXPECT_TRUE(same_bits(x.*f, y.*f));
  }
  ASSERT_EQ(a.lights.size(), b.lights.size());
  for (std::size_t i = 0; i < a.lights.size(); ++i) {
    EXPECT_TRUE(same_bits(a.lights[i].position, b.lights[i].position));
    EXPECT_TRUE(same_bits(a.lights[i].color, b.lights[i].color));
  }
  EXPECT_TRUE(same_bits(a.ambient, b.ambient));
  EXPECT_TRUE(same_bits(a.background, b.background));
  EXPECT_TRUE(same_bits(a.camera.from, b.camera.from));
  EXPECT_TRUE(same_bits(a.camera.at, b.camera.at));
  EXPECT_TRUE(same_bits(a.camera.up, b.camera.up));
  EXPECT_TRUE(same_bits(a.camera.fov_deg, b.camera.fov_deg));
  EXPECT_TRUE(same_bits(a.camera.hither, b.camera.hither));
  EXPECT_EQ(a.camera.width, b.camera.width);
  EXPECT_EQ(a.camera.height, b.camera.height);
}

TEST(NffWrite, SpdFilesRoundTripBitExactly) {
  CB_REQUIRE_SPD(spd);
  for (const char* f : {"balls-s3.nff", "gears-s2.nff", "mount-s4.nff", "rings-s3.nff",
                        "teapot-s3.nff", "tetra-s4.nff", "teapot-s1.nff"}) {
    SCOPED_TRACE(f);
    const Scene a = load_scene(spd / f);
    const std::string text = write_nff(a);
    const Scene b = parse_nff(text, "rewritten.nff");
    expect_same_nff_content(a, b);
    // Nothing of an NFF scene is lost by writing it as NFF.
    EXPECT_EQ(text.find("dropped"), std::string::npos) << text.substr(0, 400);
  }
}

TEST(NffWrite, HandMadeSceneRoundTrips) {
  const std::string text =
      "b 0.1 0.2 0.30000001\n"
      "v\nfrom 1.0000001 -5 0.1\nat 0 0 0\nup 0 0.1 1\nangle 33.3\nhither 0.001\n"
      "resolution 320 200\n"
      "l 1 2 3 0.5 0.5 0.5\nl -1 2 3 1 1 1\n"
      "f 0.9 0.8 0.7 0.6 0.4 3.0827 0 0\n"
      "s 0 0 0 1e-7\ns 0 0 1 -0.3\n"
      "c 0 0 0 1 0 0 2 0\nc 5 0 0 -1 5 0 2 -0.5\n"
      "f 1 1 1 0.1 0.1 101.148 0.9 1.5\n"
      "s 3 3 3 1\nc 0 3 0 1 0 3 2 1\n"
      "p 5\n0 0 0\n2 0 0\n2 2 0\n1 0.5 0\n0 2 0\n"
      "pp 3\n0 0 0 -0 0 1\n1 0 0 0 0 1\n0 1 0 0 0.6 0.8\n"
      "f 0.9 0.8 0.7 0.6 0.4 3.0827 0 0\n"
      "p 3\n0 0 7\n1 0 7\n0 1 7\n";
  const Scene a = parse_nff(text, "hand.nff");
  const Scene b = parse_nff(write_nff(a), "rewritten.nff");
  expect_same_nff_content(a, b);
  EXPECT_EQ(a.lights[0].color, Vec3(0.5f));
  EXPECT_EQ(a.materials.size(), 2u);
}

TEST(NffWrite, HeaderListsWhatNffCannotSay) {
  Scene s;
  s.materials.push_back(Material{});
  s.materials[0].emission = Vec3(1.0f);  // and ka = 0, which NFF reloads as 1
  Triangle t;
  t.v[1] = Vec3(1, 0, 0);
  t.v[2] = Vec3(0, 1, 0);
  s.add(t);
  s.area_lights.push_back(AreaLight{});
  s.motions.push_back(Motion{0, Vec3(1, 0, 0)});
  s.camera.aperture = 0.1f;
  const std::string text = write_nff(s);
  for (const char* what : {"area lights (1)", "motion (1)", "aperture", "material fields",
                           "triangles without normals", "ambient"})
    EXPECT_NE(text.find(what), std::string::npos) << what << "\n" << text;
  // The output is still a valid NFF scene.
  const Scene b = parse_nff(text, "lossy.nff");
  EXPECT_EQ(b.polygons.size(), 1u);
}

}  // namespace
}  // namespace cb
