// The radiance field: flat shading returns each patch's value, interpolation reproduces a
// linear function inside a subdivided square and a smooth one on a sphere, and the side a ray
// sees decides which patches answer.
#include "radiosity/radiance_field.hpp"

#include <gtest/gtest.h>

#include "core/rng.hpp"
#include "radiosity_scenes.hpp"
#include "render/surface.hpp"

namespace cb {
namespace {

using test::add_square;
using test::diffuse_material;

struct Seen {
  SurfacePoint s;
  Hit hit;
};

// What a ray from `from` toward `to` sees, through brute force.
Seen look(const Scene& scene, const test::Traced& traced, Vec3 from, Vec3 to) {
  const Ray ray{from, 0.0f, to - from, kInf};
  Seen out;
  EXPECT_TRUE(traced.strategy->intersect(ray, out.hit));
  out.s = SurfaceGeometry(scene).at(ray, out.hit);
  return out;
}

TEST(RadianceField, FlatShadingReturnsThePatchValue) {
  Scene s;
  add_square(s, Vec3(0), Vec3(1, 0, 0), Vec3(0, 1, 0), diffuse_material(s, 0.5f));
  MeshOptions o;
  o.patches = 32;
  const Mesh mesh = mesh_scene(s, o);
  std::vector<Vec3> values;
  for (std::size_t i = 0; i < mesh.patches.size(); ++i) values.push_back(Vec3(float(i)));
  const RadianceField flat(s, mesh, values, false);
  const test::Traced traced(s);
  for (const Patch& p : mesh.patches) {
    const Seen seen = look(s, traced, p.centre + Vec3(0, 0, 1), p.centre);
    EXPECT_EQ(flat.radiance(seen.s, seen.hit), values[&p - mesh.patches.data()]);
  }
}

TEST(RadianceField, InterpolationReproducesALinearFunctionInsideASquare) {
  Scene s;
  add_square(s, Vec3(0), Vec3(1, 0, 0), Vec3(0, 1, 0), diffuse_material(s, 0.5f));
  MeshOptions o;
  o.patches = 200;
  const Mesh mesh = mesh_scene(s, o);
  const auto f = [](Vec3 p) { return 1.0f + 2.0f * p.x + 0.5f * p.y; };
  std::vector<Vec3> values;
  for (const Patch& p : mesh.patches) values.push_back(Vec3(f(p.centre)));
  const RadianceField smooth(s, mesh, values, true);
  const RadianceField flat(s, mesh, values, false);
  const test::Traced traced(s);
  Rng rng(RngKey{9, 9, 9, 9});
  float smooth_error = 0.0f, flat_error = 0.0f;
  for (int k = 0; k < 500; ++k) {
    // Away from the square's border, where vertex averages see every neighbour.
    const Vec3 p(0.15f + 0.7f * rng.uniform(), 0.15f + 0.7f * rng.uniform(), 0.0f);
    const Seen seen = look(s, traced, p + Vec3(0, 0, 1), p);
    smooth_error = std::max(smooth_error, std::fabs(smooth.radiance(seen.s, seen.hit).x - f(p)));
    flat_error = std::max(flat_error, std::fabs(flat.radiance(seen.s, seen.hit).x - f(p)));
  }
  EXPECT_LT(smooth_error, 1e-4f);
  EXPECT_GT(flat_error, 0.05f);
}

TEST(RadianceField, InterpolationIsSmoothOnASphereUpToItsPoles) {
  Scene s;
  Sphere ball;
  ball.radius = 1.0f, ball.material = diffuse_material(s, 0.5f);
  s.add(ball);
  MeshOptions o;
  o.patches = 800;
  const Mesh mesh = mesh_scene(s, o);
  const auto f = [](Vec3 p) { return 2.0f + p.z + 0.5f * p.x; };
  std::vector<Vec3> values;
  for (const Patch& p : mesh.patches) values.push_back(Vec3(f(p.centre)));
  const RadianceField smooth(s, mesh, values, true);
  const test::Traced traced(s);
  Rng rng(RngKey{5, 5, 5, 5});
  float worst = 0.0f;
  for (int k = 0; k < 500; ++k) {
    const Vec3 d = glm::normalize(Vec3(rng.uniform() - 0.5f, rng.uniform() - 0.5f, rng.uniform() - 0.5f));
    const Seen seen = look(s, traced, 3.0f * d, Vec3(0));
    worst = std::max(worst, std::fabs(smooth.radiance(seen.s, seen.hit).x - f(seen.s.p)));
  }
  // Cell centres sit inside the sphere's surface chords; 20 bands by 40 sectors.
  EXPECT_LT(worst, 0.08f);
}

TEST(RadianceField, ATwoSidedSurfaceAnswersFromTheSideSeen) {
  Scene s;
  add_square(s, Vec3(0), Vec3(1, 0, 0), Vec3(0, 1, 0), diffuse_material(s, 0.5f), Side::both);
  MeshOptions o;
  o.patches = 8;
  const Mesh mesh = mesh_scene(s, o);
  std::vector<Vec3> values(mesh.patches.size());
  for (std::size_t i = 0; i < values.size(); ++i) values[i] = Vec3(mesh.patches[i].normal.z);
  const RadianceField field(s, mesh, values, true);
  const test::Traced traced(s);
  const Seen above = look(s, traced, Vec3(0.3f, 0.4f, 1), Vec3(0.3f, 0.4f, 0));
  const Seen below = look(s, traced, Vec3(0.3f, 0.4f, -1), Vec3(0.3f, 0.4f, 0));
  EXPECT_EQ(field.radiance(above.s, above.hit), Vec3(1.0f));
  EXPECT_EQ(field.radiance(below.s, below.hit), Vec3(-1.0f));
}

}  // namespace
}  // namespace cb
