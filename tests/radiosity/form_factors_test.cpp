// Ray-cast form factors against analytic values, reciprocity and row sums, the point-light
// term against a numerical integral, and the same factors through every exact strategy.
#include "radiosity/form_factors.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numeric>

#include "radiosity_scenes.hpp"
#include "render/effects_plan.hpp"
#include "render/surface.hpp"

namespace cb {
namespace {

using test::add_square;
using test::diffuse_material;
using test::Traced;

struct Couplings {
  Couplings(const Scene& scene, const MeshOptions& mo, uint32_t rays, const std::string& accel = "brute")
      : traced(scene, accel),
        mesh(mesh_scene(scene, mo)),
        surfaces(scene),
        shadows{scene, surfaces, Tracer{*traced.strategy, true}, false},
        coupling(mesh, shadows, FormFactorOptions{rays}) {}
  // F from every patch of primitive a to every patch of primitive b, over a's area.
  double factor(uint32_t a, uint32_t b) {
    double g = 0.0, area = 0.0;
    for (uint32_t i = 0; i < mesh.patches.size(); ++i) {
      if (mesh.patches[i].prim != a) continue;
      area += mesh.patches[i].area;
      for (uint32_t j = 0; j < mesh.patches.size(); ++j)
        if (mesh.patches[j].prim == b) g += coupling.coupling(i, j, counters);
    }
    return g / area;
  }
  Traced traced;
  Mesh mesh;
  SurfaceGeometry surfaces;
  ShadowContext shadows;
  PatchCoupling coupling;
  QueryCounters counters;
};

// Unit squares one apart, face to face: F = 0.19982 (Howell's catalogue, C-11).
TEST(FormFactors, ParallelUnitSquaresMatchTheAnalyticValue) {
  Scene s;
  const uint32_t m = diffuse_material(s, 0.5f);
  const uint32_t a = add_square(s, Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0), m);
  const uint32_t b = add_square(s, Vec3(0, 0, 1), Vec3(0, 1, 0), Vec3(1, 0, 0), m);
  Couplings c(s, test::by_area(1.0f / 64), 16);
  EXPECT_NEAR(c.factor(a, b), 0.19982, 5e-4);
  EXPECT_NEAR(c.factor(b, a), 0.19982, 5e-4);
  EXPECT_GT(c.counters[QueryType::formfactor][Counter::formfactor], 0u);
  EXPECT_EQ(c.counters.total()[Counter::shadow], 0u);
}

// Unit squares meeting at a right angle along an edge: F = 0.20004 (Howell, C-14). The
// integrand grows without bound at the shared edge; the exact point-to-polygon factor does not.
TEST(FormFactors, PerpendicularSquaresSharingAnEdgeMatchTheAnalyticValue) {
  Scene s;
  const uint32_t m = diffuse_material(s, 0.5f);
  const uint32_t a = add_square(s, Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0), m);
  const uint32_t b = add_square(s, Vec3(0, 0, 0), Vec3(0, 1, 0), Vec3(0, 0, 1), m);
  Couplings c(s, test::by_area(1.0f / 64), 16);
  EXPECT_NEAR(c.factor(a, b), 0.20004, 5e-4);
}

// A blocker halfway between the parallel squares, as large as they are, hides them from each
// other entirely; half as wide, it hides part.
TEST(FormFactors, ABlockerBetweenTheSquaresLowersTheFactor) {
  Scene s;
  const uint32_t m = diffuse_material(s, 0.5f);
  const uint32_t a = add_square(s, Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0), m);
  const uint32_t b = add_square(s, Vec3(0, 0, 1), Vec3(0, 1, 0), Vec3(1, 0, 0), m);
  add_square(s, Vec3(-1, -1, 0.5f), Vec3(0, 3, 0), Vec3(3, 0, 0), m, Side::both);
  Couplings c(s, test::by_area(1.0f / 16), 16);
  EXPECT_EQ(c.factor(a, b), 0.0);
}

TEST(FormFactors, KeepReciprocityAndSumToOneInAClosedBox) {
  Scene s;
  test::add_closed_box(s, diffuse_material(s, 0.5f));
  Couplings c(s, test::by_area(1.0f / 16), 16);
  const std::size_t n = c.mesh.patches.size();
  const std::vector<float> f = form_factor_matrix(c.coupling, n, c.counters, false);
  double worst_row = 0.0, mean_row = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const double row = std::accumulate(f.begin() + i * n, f.begin() + (i + 1) * n, 0.0);
    worst_row = std::max(worst_row, std::fabs(row - 1.0));
    mean_row += row / n;
    for (std::size_t j = 0; j < n; ++j) {
      const double aij = c.mesh.patches[i].area * double(f[i * n + j]);
      const double aji = c.mesh.patches[j].area * double(f[j * n + i]);
      ASSERT_NEAR(aij, aji, 1e-6 * std::max(aij, 1e-3)) << i << " " << j;
    }
  }
  EXPECT_NEAR(mean_row, 1.0, 2e-3);
  EXPECT_LT(worst_row, 0.05);
}

// Ip·cos averaged over a unit square with the light at height h over its centre, against a
// midpoint-rule integral on a fine grid.
TEST(FormFactors, PointLightTermMatchesTheIntegralOverThePatch) {
  Scene s;
  const uint32_t m = diffuse_material(s, 0.5f);
  add_square(s, Vec3(-0.5f, -0.5f, 0), Vec3(1, 0, 0), Vec3(0, 1, 0), m);
  PointLight light;
  light.position = Vec3(0, 0, 0.75f);
  light.color = Vec3(2.0f);
  s.lights.push_back(light);
  MeshOptions mo;
  mo.patches = 1;
  Couplings c(s, mo, 256);
  double term = 0.0, area = 0.0;
  for (uint32_t i = 0; i < c.mesh.patches.size(); ++i) {
    term += c.mesh.patches[i].area *
            c.coupling.point_light_term(i, s.lights, true, c.counters).x;
    area += c.mesh.patches[i].area;
  }
  double integral = 0.0;
  const int k = 400;
  for (int x = 0; x < k; ++x)
    for (int y = 0; y < k; ++y) {
      const double px = (x + 0.5) / k - 0.5, py = (y + 0.5) / k - 0.5, h = 0.75;
      integral += 2.0 * h / std::sqrt(px * px + py * py + h * h) / (k * k);
    }
  EXPECT_NEAR(term / area, integral, 5e-4 * integral);
  EXPECT_GT(c.counters[QueryType::shadow][Counter::shadow], 0u);
  EXPECT_EQ(c.counters.total()[Counter::formfactor], 0u);
}

// Visibility is exact in every strategy, so the factors are the same numbers through each.
TEST(FormFactors, EveryExactStrategyGivesTheSameFactors) {
  Scene s;
  const uint32_t m = diffuse_material(s, 0.5f);
  test::add_closed_box(s, m, 2.0f);
  Sphere ball;
  ball.center = Vec3(0.7f, 1.0f, 0.6f), ball.radius = 0.4f, ball.material = m;
  s.add(ball);
  add_square(s, Vec3(1.0f, 0.4f, 1.2f), Vec3(0.6f, 0, 0), Vec3(0, 0.8f, 0.2f), m, Side::both);
  Couplings reference(s, test::by_area(0.1f), 9, "brute");
  const std::size_t n = reference.mesh.patches.size();
  const std::vector<float> expected = form_factor_matrix(reference.coupling, n, reference.counters, false);
  for (const char* accel : {"bvh", "kdtree", "octree", "grid", "hybrid"}) {
    Couplings c(s, test::by_area(0.1f), 9, accel);
    EXPECT_EQ(form_factor_matrix(c.coupling, n, c.counters, false), expected) << accel;
    EXPECT_EQ(c.counters.total()[Counter::formfactor],
              reference.counters.total()[Counter::formfactor]) << accel;
  }
}

}  // namespace
}  // namespace cb
