// Meshing: patch areas add up to the surfaces', points land on their primitive and patch, every
// side a surface shows gets its own patches, and a mesh past the cap is refused up front.
#include "radiosity/mesh.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "core/error.hpp"
#include "core/rng.hpp"
#include "radiosity_scenes.hpp"
#include "test_support.hpp"

namespace cb {
namespace {

using test::add_square;
using test::diffuse_material;

Scene mixed_scene() {
  Scene s;
  const uint32_t m = diffuse_material(s, 0.8f);
  add_square(s, Vec3(0), Vec3(2, 0, 0), Vec3(0, 3, 0), m);
  Sphere ball;
  ball.center = Vec3(1, 1, 1), ball.radius = 0.5f, ball.material = m;
  s.add(ball);
  Cone cone;
  cone.base = Vec3(3, 0, 0), cone.base_radius = 0.5f, cone.apex = Vec3(3, 0, 2);
  cone.apex_radius = 0.2f, cone.material = m;
  s.add(cone);
  Triangle t;
  t.v[0] = Vec3(0, 0, 3), t.v[1] = Vec3(1, 0, 3), t.v[2] = Vec3(0, 1, 3.5f), t.material = m;
  t.side = Side::both;
  s.add(t);
  AreaLight light;
  light.position = Vec3(0, 0, 5), light.u = Vec3(1, 0, 0), light.v = Vec3(0, 0.5f, 0);
  s.area_lights.push_back(light);
  return s;
}

TEST(RadiosityMesh, PatchAreasAddUpToEachSurface) {
  const Scene s = mixed_scene();
  MeshOptions o;
  o.patches = 300;
  const Mesh mesh = mesh_scene(s, o);
  std::vector<double> per_prim(s.primitive_count(), 0.0);
  double light = 0.0;
  for (const Patch& p : mesh.patches) {
    ASSERT_GT(p.area, 0.0f);
    if (p.prim == kNoPrim) light += p.area;
    else per_prim[p.prim] += p.area;
  }
  const double cone_slant = std::sqrt(4.0 + 0.09);
  EXPECT_NEAR(per_prim[0], 6.0, 1e-4);
  EXPECT_NEAR(per_prim[1], 4.0 * kPi * 0.25, 1e-4);
  EXPECT_NEAR(per_prim[2], kPi * (0.5 + 0.2) * cone_slant, 1e-4);
  EXPECT_NEAR(per_prim[3], 2 * 0.5 * std::sqrt(1.25), 1e-4);  // both sides
  EXPECT_NEAR(light, 0.5, 1e-5);
  for (uint32_t i = mesh.light_patches_begin; i < mesh.patches.size(); ++i)
    EXPECT_EQ(mesh.patches[i].prim, kNoPrim);
  EXPECT_NEAR(double(mesh.patches.size()), 300.0, 150.0);
}

// Every sample of a patch lies on its primitive, on the side its normal says, and locating it
// again finds the patch it came from.
TEST(RadiosityMesh, SamplesLieOnTheSurfaceAndLocateBackToTheirPatch) {
  const Scene s = mixed_scene();
  MeshOptions o;
  o.patches = 200;
  const Mesh mesh = mesh_scene(s, o);
  Rng rng(RngKey{1, 2, 3, 4});
  for (uint32_t i = 0; i < mesh.light_patches_begin; ++i) {
    const Patch& p = mesh.patches[i];
    for (int k = 0; k < 8; ++k) {
      const Vec2 u(0.05f + 0.9f * rng.uniform(), 0.05f + 0.9f * rng.uniform());
      const PatchPoint q = p.at(u);
      const PrimRef ref = s.prims[p.prim];
      float bu = 0.0f, bv = 0.0f;
      if (ref.type == PrimType::sphere) {
        EXPECT_NEAR(glm::length(q.p - s.spheres[ref.index].center), 0.5f, 1e-5f);
      } else if (ref.type == PrimType::polygon || ref.type == PrimType::triangle) {
        // The point's barycentrics in its base triangle, as a strategy's hit reports them.
        Vec3 a, b, c;
        uint32_t sub = 0;
        if (ref.type == PrimType::triangle) {
          a = s.triangles[ref.index].v[0], b = s.triangles[ref.index].v[1];
          c = s.triangles[ref.index].v[2];
        } else {
          const uint32_t per = mesh.prims[p.prim].n * mesh.prims[p.prim].n;
          const uint32_t first = mesh.prims[p.prim].first[p.sign > 0 ? 0 : 1];
          sub = (i - first) / per;
          const auto& t = mesh.polygon_triangles[mesh.polygon_first_triangle[ref.index] + sub];
          a = s.polygon_vertices[t[0]], b = s.polygon_vertices[t[1]], c = s.polygon_vertices[t[2]];
        }
        const Vec3 e1 = b - a, e2 = c - a, d = q.p - a;
        const float d11 = glm::dot(e1, e1), d12 = glm::dot(e1, e2), d22 = glm::dot(e2, e2);
        const float d1 = glm::dot(d, e1), d2 = glm::dot(d, e2), den = d11 * d22 - d12 * d12;
        bu = (d22 * d1 - d12 * d2) / den, bv = (d11 * d2 - d12 * d1) / den;
        EXPECT_NEAR(glm::dot(q.p - a, glm::normalize(glm::cross(e1, e2))), 0.0f, 1e-5f);
        const PatchLocation at = mesh.locate(s, p.prim, p.sign < 0, q.p, bu, bv, sub);
        EXPECT_EQ(at.patch, i);
        continue;
      }
      const PatchLocation at = mesh.locate(s, p.prim, p.sign < 0, q.p, bu, bv, 0);
      EXPECT_EQ(at.patch, i) << "primitive " << p.prim;
    }
  }
}

TEST(RadiosityMesh, EachShownSideHasItsOwnPatchesFacingOutOfIt) {
  Scene s;
  const uint32_t m = diffuse_material(s, 0.5f);
  add_square(s, Vec3(0), Vec3(1, 0, 0), Vec3(0, 1, 0), m, Side::front);
  add_square(s, Vec3(0, 0, 1), Vec3(1, 0, 0), Vec3(0, 1, 0), m, Side::back);
  add_square(s, Vec3(0, 0, 2), Vec3(1, 0, 0), Vec3(0, 1, 0), m, Side::both);
  Sphere inside;
  inside.radius = 3.0f, inside.side = Side::back, inside.material = m;
  s.add(inside);
  MeshOptions o;
  o.patches = 100;
  const Mesh mesh = mesh_scene(s, o);
  EXPECT_NE(mesh.prims[0].first[0], PrimPatches::kNone);
  EXPECT_EQ(mesh.prims[0].first[1], PrimPatches::kNone);
  EXPECT_EQ(mesh.prims[1].first[0], PrimPatches::kNone);
  EXPECT_NE(mesh.prims[1].first[1], PrimPatches::kNone);
  EXPECT_NE(mesh.prims[2].first[0], PrimPatches::kNone);
  EXPECT_NE(mesh.prims[2].first[1], PrimPatches::kNone);
  EXPECT_EQ(mesh.patches[mesh.prims[0].first[0]].normal.z, 1.0f);
  EXPECT_EQ(mesh.patches[mesh.prims[1].first[1]].normal.z, -1.0f);
  EXPECT_EQ(mesh.patches[mesh.prims[2].first[1]].normal.z, -1.0f);
  const Patch& cell = mesh.patches[mesh.prims[3].first[0]];
  EXPECT_LT(glm::dot(cell.normal, cell.centre), 0.0f);  // the inside of the sphere faces in
}

TEST(RadiosityMesh, AMeshPastTheCapIsRefusedNamingTheFlag) {
  const Scene s = mixed_scene();
  MeshOptions o;
  o.patch_area = 1e-6f;
  o.max_patches = 1000;
  const std::string message = test::input_error([&] { mesh_scene(s, o); });
  EXPECT_NE(message.find("--max-patches 1000"), std::string::npos) << message;
  o.patch_area = 1e-30f;  // counts past every integer type: still one line
  EXPECT_NE(test::input_error([&] { mesh_scene(s, o); }).find("--max-patches"), std::string::npos);
  o.patch_area = std::nanf("");
  EXPECT_THROW(mesh_scene(s, o), UsageError);
}

}  // namespace
}  // namespace cb
