// OBJ/MTL loading: faces and their types, the MTL -> Material mapping, the made-up camera and
// light, and bad input reported with file and line.
#include "io/obj.hpp"

#include <gtest/gtest.h>

#include "core/error.hpp"
#include "io/scene_io.hpp"
#include "test_support.hpp"

namespace cb {
namespace {

TEST(Obj, CubeWithMaterials) {
  const Scene s = load_scene(test::source_path("tests/data/cube.obj"));
  EXPECT_EQ(s.name, "cube");
  ASSERT_EQ(s.polygons.size(), 7u);  // six quads and the triangle without normals
  ASSERT_EQ(s.triangles.size(), 1u);
  EXPECT_EQ(s.primitive_count(), 8u);
  for (const Polygon& p : s.polygons) EXPECT_EQ(p.side, Side::both);
  EXPECT_EQ(s.polygons[1].vertex_count, 4u);
  EXPECT_EQ(s.polygon_vertices[s.polygons[1].first_vertex + 1], Vec3(0, 1, 0));

  ASSERT_GE(s.materials.size(), 2u);
  const Material& red = s.materials[s.polygons[1].material];
  EXPECT_EQ(red.name, "red");
  EXPECT_EQ(red.color, Vec3(0.8f, 0.1f, 0.1f));
  EXPECT_EQ(red.kd, 1.0f);
  EXPECT_EQ(red.ka, 0.1f);
  EXPECT_EQ(red.ks, 0.5f);
  EXPECT_EQ(red.shine, 32.0f);
  EXPECT_EQ(red.kt, 0.0f);
  EXPECT_EQ(red.ior, 1.0f);  // Ni 0 on an opaque material

  const Triangle& lid = s.triangles[0];
  EXPECT_TRUE(lid.has_normals);
  EXPECT_EQ(lid.v[2], Vec3(1, 1, 1));
  EXPECT_EQ(lid.n[2], Vec3(0, 0.6f, 0.8f));
  const Material& glass = s.materials[lid.material];
  EXPECT_EQ(glass.name, "glass");
  EXPECT_FLOAT_EQ(glass.kt, 0.75f);
  EXPECT_EQ(glass.ior, 1.5f);
  EXPECT_EQ(glass.emission, Vec3(0.5f, 0.25f, 0.0f));
  EXPECT_EQ(glass.shine, 200.0f);

  // The triangle before any `usemtl` (negative indices) has the default material.
  EXPECT_EQ(s.prims[0].type, PrimType::polygon);
  const Polygon& plain = s.polygons[0];
  EXPECT_EQ(s.polygon_vertices[plain.first_vertex], Vec3(1, 0, 0));
  EXPECT_EQ(s.materials[plain.material].name, "obj_default");

  // A camera that sees the whole cube and one light.
  ASSERT_EQ(s.lights.size(), 1u);
  const Box3 b = s.bounds();
  const CameraFrame f(s.camera, s.camera.width, s.camera.height);
  for (int corner = 0; corner < 8; ++corner) {
    const Vec3 p((corner & 1) ? b.hi.x : b.lo.x, (corner & 2) ? b.hi.y : b.lo.y,
                 (corner & 4) ? b.hi.z : b.lo.z);
    const Vec3 d = glm::normalize(p - s.camera.from);
    EXPECT_GT(glm::dot(d, f.forward), std::cos(glm::radians(s.camera.fov_deg) * 0.5f));
  }
}

void expect_error(const std::string& obj, const std::string& fragment) {
  try {
    parse_obj(obj, "bad.obj", test::source_path("tests/data"));
    ADD_FAILURE() << "no error for:\n" << obj;
  } catch (const InputError& e) {
    const std::string msg = e.what();
    EXPECT_EQ(msg.rfind("bad.obj:", 0), 0u) << msg;
    EXPECT_NE(msg.find(fragment), std::string::npos) << msg;
    EXPECT_EQ(msg.find('\n'), std::string::npos) << msg;
  }
}

TEST(ObjBadInput, ErrorsNameFileAndLine) {
  expect_error("v 0 0 0\nv 1 0 0\nv 0 nan 0\nf 1 2 3\n", "bad.obj:3: not a finite float 'nan'");
  expect_error("v 0 0 0\nv 1 0 0\nv 0 1x 0\nf 1 2 3\n", "bad.obj:3: malformed number '1x'");
  expect_error("v 0 0 0\nv 1 0\nv 0 1 0\nf 1 2 3\n", "bad.obj:2: 'v' needs 3 numbers, found 2");
  expect_error("v 0 0 0\nv 1 0 0\nv 0 1 0\n\nf 1 2 4\n", "bad.obj:5: vertex index out of range");
  expect_error("v 0 0 0\nv 1 0 0\nv 0 1 0\nvn 0 0 1\nf 1//1 2//1 3//2\n",
               "bad.obj:5: normal index out of range");
  expect_error("v 0 0 0\nv 1 0 0\nv 2 0 0\nf 1 2 3\n", "bad.obj:4: polygon has zero area");
  expect_error("v 0 0 0\nv 1 0 0\nv 0 1 0\n", "no faces");
  expect_error("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2\nf 1 2 3\n", "bad.obj:4: face needs at least 3 vertices, has 2");
  expect_error("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\nf 1 2 0\n", "line 5");
  expect_error("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\nusemtl nope\nf 1 2 3\n", "'nope' ] not found");
  expect_error("mtllib missing.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n", "missing.mtl");
  expect_error("", "no faces");
}

}  // namespace
}  // namespace cb
