// Hemicube form factors: against the analytic value, against ray casting in a closed box (row
// sums, reciprocity within the hemicube's discretisation), and the same rows through the
// z-buffer's item buffer as through brute-force ray casting.
#include "radiosity/hemicube.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numeric>

#include "radiosity/form_factors.hpp"
#include "radiosity_scenes.hpp"
#include "render/direct_light.hpp"

namespace cb {
namespace {

using test::add_square;
using test::diffuse_material;
using test::Traced;

std::vector<float> hemicube_rows(const Scene& s, const Mesh& mesh, const Strategy& strategy,
                                 uint32_t resolution, QueryCounters& counters) {
  const SurfaceGeometry surfaces(s);
  const Hemicube hemicube(s, mesh, surfaces, strategy, resolution, true);
  const std::size_t n = mesh.patches.size();
  std::vector<float> f(n * n, 0.0f), row(n);
  for (std::size_t i = 0; i < n; ++i) {
    std::fill(row.begin(), row.end(), 0.0f);
    hemicube.add_row(uint32_t(i), row, counters);
    std::copy(row.begin(), row.end(), f.begin() + i * n);
  }
  return f;
}

// Patch centres stand for their patches, so the error shrinks with the patches; at 1/64 of
// the squares' area it is well below 1 %.
TEST(Hemicube, ParallelUnitSquaresMatchTheAnalyticValue) {
  Scene s;
  const uint32_t m = diffuse_material(s, 0.5f);
  const uint32_t a = add_square(s, Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0), m);
  add_square(s, Vec3(0, 0, 1), Vec3(0, 1, 0), Vec3(1, 0, 0), m);
  const Mesh mesh = mesh_scene(s, test::by_area(1.0f / 64));
  Traced traced(s);
  QueryCounters counters;
  const std::vector<float> f = hemicube_rows(s, mesh, *traced.strategy, 128, counters);
  const std::size_t n = mesh.patches.size();
  double factor = 0.0, area_a = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    if (mesh.patches[i].prim != a) continue;
    area_a += mesh.patches[i].area;
    for (std::size_t j = 0; j < n; ++j)
      if (mesh.patches[j].prim != a) factor += mesh.patches[i].area * f[i * n + j];
  }
  EXPECT_NEAR(factor / area_a, 0.19982, 0.002);
  EXPECT_GT(counters[QueryType::formfactor][Counter::formfactor], 0u);
}

// Face to face, the box's factors are the analytic ones (opposite faces 0.19982, adjacent
// 0.20004): ray casting to 0.75 % (grazing rays along the box's edges), the hemicube to 3 % (a
// sub-triangle's centroid stands nearer to or farther from the shared edge than its patch
// does, by orientation); patch by patch, the hemicube's rows sum to its discrete 1 and keep
// reciprocity only as well as a patch centre stands for its patch next to a neighbour.
TEST(Hemicube, AgreesWithRayCastingAndTheAnalyticValuesInAClosedBox) {
  Scene s;
  test::add_closed_box(s, diffuse_material(s, 0.5f));
  const Mesh mesh = mesh_scene(s, test::by_area(1.0f / 16));
  Traced traced(s);
  QueryCounters counters;
  const std::vector<float> hc = hemicube_rows(s, mesh, *traced.strategy, 64, counters);
  const SurfaceGeometry surfaces(s);
  const ShadowContext shadows{s, surfaces, Tracer{*traced.strategy, false}, false};
  const PatchCoupling coupling(mesh, shadows, FormFactorOptions{64});
  const std::vector<float> rc = form_factor_matrix(coupling, mesh.patches.size(), counters, false);
  const std::size_t n = mesh.patches.size();
  double worst_sum = 0.0, worst_reciprocity = 0.0;
  double face_hc[6][6] = {}, face_rc[6][6] = {};
  for (std::size_t i = 0; i < n; ++i) {
    const double sum = std::accumulate(hc.begin() + i * n, hc.begin() + (i + 1) * n, 0.0);
    worst_sum = std::max(worst_sum, std::fabs(sum - 1.0));
    const uint32_t fi = mesh.patches[i].prim;
    for (std::size_t j = 0; j < n; ++j) {
      const double ai = mesh.patches[i].area, aj = mesh.patches[j].area;
      worst_reciprocity = std::max(worst_reciprocity, std::fabs(ai * hc[i * n + j] - aj * hc[j * n + i]) / ai);
      face_hc[fi][mesh.patches[j].prim] += ai * hc[i * n + j];
      face_rc[fi][mesh.patches[j].prim] += ai * rc[i * n + j];
    }
  }
  EXPECT_LT(worst_sum, 2e-3);
  EXPECT_LT(worst_reciprocity, 0.06);
  for (int a = 0; a < 6; ++a)
    for (int b = 0; b < 6; ++b) {
      if (a == b) continue;
      const double analytic = (a ^ 1) == b ? 0.19982 : 0.20004;  // faces pair up 0-1, 2-3, 4-5
      EXPECT_NEAR(face_hc[a][b], analytic, 0.006) << a << " to " << b;
      EXPECT_NEAR(face_rc[a][b], analytic, 0.0015) << a << " to " << b;
    }
}

// The z-buffer strategy answers each face's eye rays from its item buffer: the visible patches,
// hence the rows, are the ones brute-force ray casting finds.
TEST(Hemicube, TheItemBufferGivesTheRowsOfRayCasting) {
  Scene s;
  const uint32_t m = diffuse_material(s, 0.5f);
  test::add_closed_box(s, m, 2.0f);
  Sphere ball;
  ball.center = Vec3(0.8f, 1.1f, 0.6f), ball.radius = 0.4f, ball.material = m;
  s.add(ball);
  add_square(s, Vec3(1.0f, 0.3f, 1.2f), Vec3(0.6f, 0, 0), Vec3(0, 0.8f, 0.2f), m, Side::both);
  const Mesh mesh = mesh_scene(s, test::by_area(0.1f));
  Traced brute(s, "brute"), zbuffer(s, "zbuffer");
  QueryCounters brute_counts, zbuffer_counts;
  EXPECT_EQ(hemicube_rows(s, mesh, *zbuffer.strategy, 32, zbuffer_counts),
            hemicube_rows(s, mesh, *brute.strategy, 32, brute_counts));
  EXPECT_EQ(zbuffer_counts.total()[Counter::formfactor], brute_counts.total()[Counter::formfactor]);
  EXPECT_GT(zbuffer_counts.total()[Counter::fragment], 0u);
}

}  // namespace
}  // namespace cb
