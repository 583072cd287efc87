// The solvers: a closed furnace converges to the geometric series Le / (1 - ρ), both solvers
// agree, counts and radiance do not depend on the thread count, the counters show only the
// queries a scene needs, and scenes or options a solver cannot serve are refused.
#include "radiosity/solver.hpp"

#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include "core/error.hpp"
#include "radiosity/form_factors.hpp"
#include "render/surface.hpp"
#include "radiosity_scenes.hpp"
#include "test_support.hpp"

namespace cb {
namespace {

using test::add_square;
using test::diffuse_material;
using test::Traced;

SolveOptions quiet(SolverKind kind, double tolerance = 1e-4) {
  SolveOptions o;
  o.kind = kind;
  o.tolerance = tolerance;
  o.progress = false;
  return o;
}

// Every wall emits Le = 1 and reflects ρ = 0.6: L = Le·(1 + ρ + ρ² + ...) = 2.5 everywhere,
// to within the form factors' row-sum error (0.1 % on average here), by ray casting and by
// hemicubes, with either solver.
TEST(RadiositySolver, AClosedFurnaceConvergesToTheGeometricSeries) {
  Scene s;
  test::add_closed_box(s, diffuse_material(s, 0.6f, Vec3(1.0f), Vec3(1.0f)));
  const Mesh mesh = mesh_scene(s, test::by_count(150));
  Traced traced(s);
  for (const uint32_t hemicube : {0u, 32u})
    for (const SolverKind kind : {SolverKind::gauss_seidel, SolverKind::progressive}) {
      // Progressive to 1e-3 of the emitted power: each hemicube shot is 3000 rays.
      SolveOptions o = quiet(kind, kind == SolverKind::progressive ? 1e-3 : 1e-4);
      o.ambient = false;
      const std::string what = std::string(solver_name(kind)) + (hemicube ? " hemicube" : "");
      const RadiosityResult r = solve_radiosity(s, mesh, *traced.strategy, {16, hemicube}, o);
      EXPECT_TRUE(r.converged) << what;
      // Progressive refinement spreads each shot by the shooter's hemicube, whose factors keep
      // reciprocity to 6 % only next to the box's edges (hemicube_test.cpp): there a patch may be 10 %
      // off, while the mean holds.
      const float per_patch = kind == SolverKind::progressive && hemicube ? 0.25f : 0.1f;
      double mean = 0.0;
      for (const Vec3& l : r.radiance) {
        EXPECT_NEAR(l.x, 2.5f, per_patch) << what;
        mean += l.x / r.radiance.size();
      }
      EXPECT_NEAR(mean, 2.5, 0.01) << what;
    }
}

Scene lit_room() {
  Scene s;
  const uint32_t white = diffuse_material(s, 0.7f);
  const uint32_t red = diffuse_material(s, 0.7f, Vec3(0.8f, 0.1f, 0.1f));
  test::add_closed_box(s, white, 2.0f);
  add_square(s, Vec3(0.5f, 0.5f, 0.5f), Vec3(1, 0, 0), Vec3(0, 1, 0), red, Side::both);
  AreaLight light;
  light.position = Vec3(0.75f, 0.75f, 1.99f), light.u = Vec3(0, 0.5f, 0), light.v = Vec3(0.5f, 0, 0);
  light.color = Vec3(10.0f);
  s.area_lights.push_back(light);
  PointLight lamp;
  lamp.position = Vec3(1.5f, 1.5f, 1.0f), lamp.color = Vec3(0.5f);
  s.lights.push_back(lamp);
  return s;
}

TEST(RadiositySolver, GaussSeidelAndProgressiveRefinementAgree) {
  const Scene s = lit_room();
  const Mesh mesh = mesh_scene(s, test::by_count(200));
  Traced traced(s);
  const RadiosityResult gs = solve_radiosity(s, mesh, *traced.strategy, {9}, quiet(SolverKind::gauss_seidel));
  const RadiosityResult pr = solve_radiosity(s, mesh, *traced.strategy, {9}, quiet(SolverKind::progressive));
  ASSERT_TRUE(gs.converged && pr.converged);
  float brightest = 0.0f, worst = 0.0f;
  for (std::size_t i = 0; i < gs.radiance.size(); ++i) {
    brightest = std::max(brightest, max_component(gs.radiance[i]));
    worst = std::max(worst, max_component(glm::abs(gs.radiance[i] - pr.radiance[i])));
  }
  EXPECT_LT(worst, 2e-3f * brightest);
}

TEST(RadiositySolver, CountsAndRadianceDoNotDependOnTheThreadCount) {
  const Scene s = lit_room();
  const Mesh mesh = mesh_scene(s, test::by_count(120));
  Traced traced(s, "bvh");
  for (const SolverKind kind : {SolverKind::gauss_seidel, SolverKind::progressive}) {
    RadiosityResult one, two;
    {
      tbb::global_control c(tbb::global_control::max_allowed_parallelism, 1);
      one = solve_radiosity(s, mesh, *traced.strategy, {4}, quiet(kind, 1e-3));
    }
    {
      tbb::global_control c(tbb::global_control::max_allowed_parallelism, 2);
      two = solve_radiosity(s, mesh, *traced.strategy, {4}, quiet(kind, 1e-3));
    }
    EXPECT_EQ(one.counters, two.counters) << solver_name(kind);
    EXPECT_EQ(one.radiance, two.radiance) << solver_name(kind);
    EXPECT_GT(one.counters.total()[Counter::bound_box], 0u);
  }
}

// Shadow rays only where point lights are, form-factor rays only between patches; no other
// query type is ever traced.
TEST(RadiositySolver, CountersShowOnlyTheQueriesTheSceneNeeds) {
  Scene s = lit_room();
  s.lights.clear();
  const Mesh mesh = mesh_scene(s, test::by_count(100));
  Traced traced(s);
  const RadiosityResult r = solve_radiosity(s, mesh, *traced.strategy, {4}, quiet(SolverKind::gauss_seidel));
  for (std::size_t q = 0; q < kQueryTypeCount; ++q) {
    if (QueryType(q) == QueryType::formfactor) continue;
    EXPECT_EQ(r.counters.by_type[q], Counters{}) << query_type_name(QueryType(q));
  }
  EXPECT_GT(r.counters[QueryType::formfactor][Counter::formfactor], 0u);
}

// One ray per factor. Were each pair sampled at points of its own, a patch's factors could sum
// far past 1 and the iteration grow without bound. Sampled at the patch's own points they stay
// bounded toward planar patches; the reciprocal entries, estimated from the other patch's
// points, still let a row near an edge pass 1 (the bound below is loose), and both solvers
// converge with no wall outshining the lamp.
TEST(RadiositySolver, OneRayPerFactorStaysBounded) {
  Scene s = lit_room();
  Sphere ball;
  ball.center = Vec3(1.4f, 0.6f, 0.5f), ball.radius = 0.4f, ball.material = 0;
  s.add(ball);
  const Mesh mesh = mesh_scene(s, test::by_count(300));
  Traced traced(s);
  const SurfaceGeometry surfaces(s);
  const ShadowContext shadows{s, surfaces, Tracer{*traced.strategy, false}, false};
  const PatchCoupling coupling(mesh, shadows, FormFactorOptions{1});
  QueryCounters counters;
  const std::size_t n = mesh.patches.size();
  const std::vector<float> f = form_factor_matrix(coupling, n, counters, false);
  double worst = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    double sum = 0.0;
    for (std::size_t j = 0; j < n; ++j) sum += f[i * n + j];
    worst = std::max(worst, sum);
  }
  EXPECT_LT(worst, 2.5);
  for (const SolverKind kind : {SolverKind::gauss_seidel, SolverKind::progressive}) {
    const RadiosityResult r = solve_radiosity(s, mesh, *traced.strategy, {1}, quiet(kind, 1e-3));
    EXPECT_TRUE(r.converged) << solver_name(kind);
    for (uint32_t i = 0; i < mesh.light_patches_begin; ++i)
      ASSERT_LT(max_component(r.radiance[i]), 10.0f) << solver_name(kind) << " patch " << i;
  }
}

// A closed box that absorbs nothing (ρ = 1) has no finite solution: Gauss–Seidel stops with an
// error instead of saving ever larger numbers.
TEST(RadiositySolver, ADivergingIterationStopsWithAnError) {
  Scene s;
  test::add_closed_box(s, diffuse_material(s, 1.0f, Vec3(1.0f), Vec3(1.0f)));
  const Mesh mesh = mesh_scene(s, test::by_count(50));
  Traced traced(s);
  SolveOptions o = quiet(SolverKind::gauss_seidel, 1e-6);
  o.max_iterations = 100000;
  try {
    solve_radiosity(s, mesh, *traced.strategy, {4}, o);
    ADD_FAILURE() << "no error";
  } catch (const UsageError& e) {
    EXPECT_NE(std::string(e.what()).find("diverges"), std::string::npos) << e.what();
  }
}

TEST(RadiositySolver, RefusesScenesWithNothingToSolve) {
  Scene dark;
  test::add_closed_box(dark, diffuse_material(dark, 0.5f));
  const Mesh dark_mesh = mesh_scene(dark, test::by_count(50));
  Traced dark_traced(dark);
  EXPECT_NE(test::input_error([&] {
              solve_radiosity(dark, dark_mesh, *dark_traced.strategy, {4}, quiet(SolverKind::automatic));
            }).find("no emitter"),
            std::string::npos);

  Scene black = lit_room();
  for (Material& m : black.materials) m.kd = 0.0f;
  const Mesh black_mesh = mesh_scene(black, test::by_count(50));
  Traced black_traced(black);
  EXPECT_NE(test::input_error([&] {
              solve_radiosity(black, black_mesh, *black_traced.strategy, {4}, quiet(SolverKind::automatic));
            }).find("no diffuse surface"),
            std::string::npos);
}

TEST(RadiositySolver, AFullMatrixPastTheCapIsRefusedNamingProgressive) {
  const Scene s = lit_room();
  const Mesh mesh = mesh_scene(s, test::by_count(1200));
  Traced traced(s);
  SolveOptions o = quiet(SolverKind::gauss_seidel);
  o.max_matrix_mb = 1;
  try {
    solve_radiosity(s, mesh, *traced.strategy, {1}, o);
    ADD_FAILURE() << "no error";
  } catch (const UsageError& e) {
    EXPECT_NE(std::string(e.what()).find("--solver progressive"), std::string::npos) << e.what();
  }
  o.kind = SolverKind::automatic;  // chooses progressive by itself (a few shots show it)
  o.max_shots = 3;
  const RadiosityResult r = solve_radiosity(s, mesh, *traced.strategy, {1}, o);
  EXPECT_EQ(r.solver, SolverKind::progressive);
  EXPECT_EQ(r.iterations, 3u);
  EXPECT_FALSE(r.converged);
}

}  // namespace
}  // namespace cb
