// Workload ray sets: shadow rays point at lights from just off the surface, diffuse directions
// are cosine-distributed in the normal's hemisphere and reproducible from their key.
#include "harness/ray_sets.hpp"

#include <gtest/gtest.h>

#include "accel/registry.hpp"
#include "harness/cells.hpp"
#include "io/scene_limits.hpp"
#include "radiosity/form_factors.hpp"
#include "harness/scene_work.hpp"
#include "harness_fixtures.hpp"
#include "render/surface.hpp"

namespace cb {
namespace {

TEST(RaySets, CosineDirectionsAreUnitInTheHemisphereAndKeyed) {
  const Vec3 n = glm::normalize(Vec3(0.3f, -0.5f, 0.8f));
  double mean_cos = 0;
  const int count = 20000;
  for (int i = 0; i < count; ++i) {
    const Vec3 d = cosine_direction(n, 7, uint64_t(i), 0);
    EXPECT_NEAR(glm::length(d), 1.0f, 1e-5f);
    ASSERT_GE(glm::dot(d, n), 0.0f);
    mean_cos += glm::dot(d, n) / count;
  }
  EXPECT_NEAR(mean_cos, 2.0 / 3.0, 0.01);  // E[cos θ] of the cosine distribution
  EXPECT_EQ(cosine_direction(n, 7, 5, 1), cosine_direction(n, 7, 5, 1));
  EXPECT_NE(cosine_direction(n, 7, 5, 1), cosine_direction(n, 7, 5, 2));
  EXPECT_NE(cosine_direction(n, 7, 5, 1), cosine_direction(n, 8, 5, 1));
}

TEST(RaySets, SharedWorkloadsAreConsistent) {
  nlohmann::json doc = test::tiny_experiment({300}, 24);
  doc["workloads"].push_back({{"type", "diffuse"}, {"resolution", {24, 24}}, {"samples", 3}});
  const Experiment e = test::experiment_from(doc);
  const auto work = prepare_scene(e, expand_cells(e).scenes[0]);
  const RaySet& eye = work->ray_sets[0];
  ASSERT_EQ(eye.rays.size(), 24u * 24u);
  std::size_t hits = 0;
  for (const Hit& h : eye.expected_hits) hits += h.found();
  ASSERT_GT(hits, 0u);
  const RaySet& shadow = work->ray_sets[1];
  EXPECT_EQ(shadow.query, Query::any);
  EXPECT_LE(shadow.rays.size(), hits * work->scene.lights.size());
  for (const Ray& r : shadow.rays) {
    EXPECT_EQ(r.tmin, 0.0f);
    bool aims_at_light = false;
    for (const PointLight& l : work->scene.lights)
      aims_at_light |= glm::length(r.org + r.tmax * r.dir - l.position) < 1e-3f * (1 + glm::length(l.position));
    EXPECT_TRUE(aims_at_light);
  }
  EXPECT_EQ(work->ray_sets[2].rays.size(), hits * 3);
  // Generated again, the sets are identical ray for ray.
  const auto again = prepare_scene(e, expand_cells(e).scenes[0]);
  for (std::size_t w = 0; w < 3; ++w)
    for (std::size_t i = 0; i < work->ray_sets[w].rays.size(); ++i) {
      ASSERT_EQ(work->ray_sets[w].rays[i].org, again->ray_sets[w].rays[i].org);
      ASSERT_EQ(work->ray_sets[w].rays[i].dir, again->ray_sets[w].rays[i].dir);
    }
}

// Reflection rays: one per eye hit, leaving the surface on the eye's side, each the eye ray's
// mirror image about the hit's normal (the angle of incidence equals the angle of reflection).
TEST(RaySets, ReflectionRaysMirrorTheEyeRayAtEveryHit) {
  nlohmann::json doc = test::tiny_experiment({300}, 24);
  doc["workloads"] = {{{"type", "eye"}, {"resolution", {24, 24}}},
                      {{"type", "reflection"}, {"resolution", {24, 24}}}};
  const Experiment e = test::experiment_from(doc);
  EXPECT_EQ(e.workloads[1].name, "reflection-24x24");
  const auto work = prepare_scene(e, expand_cells(e).scenes[0]);
  const RaySet& eye = work->ray_sets[0];
  const RaySet& mirror = work->ray_sets[1];
  EXPECT_EQ(mirror.query, Query::closest);
  EXPECT_EQ(mirror.ray_type, Counter::reflection);
  const SurfaceGeometry geometry(work->scene);
  std::size_t k = 0;
  for (std::size_t i = 0; i < eye.rays.size(); ++i) {
    if (!eye.expected_hits[i].found()) continue;
    ASSERT_LT(k, mirror.rays.size());
    const SurfacePoint sp = geometry.at(eye.rays[i], eye.expected_hits[i]);
    const Vec3 in = glm::normalize(eye.rays[i].dir), out = mirror.rays[k].dir;
    EXPECT_NEAR(glm::dot(out, sp.ns), -glm::dot(in, sp.ns), 1e-5f);
    EXPECT_NEAR(glm::length(glm::cross(in, sp.ns) - glm::cross(out, sp.ns)), 0.0f, 1e-4f);
    EXPECT_LT(glm::length(mirror.rays[k].org - sp.p), 1e-3f * (1 + glm::length(sp.p)));
    ++k;
  }
  EXPECT_EQ(k, mirror.rays.size());
  EXPECT_EQ(mirror.expected_hits.size(), mirror.rays.size());
}

// The formfactor workload is the rays radiosity's coupling traces for the shots it names: as
// many, and answered alike by the reference.
TEST(RaySets, FormFactorWorkloadIsTheCouplingsRays) {
  nlohmann::json doc = test::tiny_experiment({300}, 24);
  doc["workloads"] = {{{"type", "formfactor"}, {"patches", 150}, {"shots", 3}, {"samples", 2}}};
  const Experiment e = test::experiment_from(doc);
  EXPECT_EQ(e.workloads[0].name, "formfactor-p150-x3-s2");
  const auto work = prepare_scene(e, expand_cells(e).scenes[0]);
  const RaySet& set = work->ray_sets[0];
  EXPECT_EQ(set.query, Query::any);
  EXPECT_EQ(set.ray_type, Counter::formfactor);
  ASSERT_GT(set.rays.size(), 0u);

  MeshOptions options;
  options.patches = 150;
  options.max_patches = uint32_t(SceneLimits{}.max_pixels);
  const Mesh mesh = mesh_scene(work->scene, options);
  const PrimitiveSet prims(work->scene);
  const auto brute = make_strategy("brute", nlohmann::json::object(), prims);
  const SurfaceGeometry surfaces(work->scene);
  const ShadowContext shadows{work->scene, surfaces, Tracer{*brute, true}, false};
  const PatchCoupling coupling(mesh, shadows, FormFactorOptions{2});
  QueryCounters counters;
  const std::size_t n = mesh.patches.size();
  for (std::size_t k = 0; k < 3; ++k)
    for (uint32_t j = 0; j < n; ++j) coupling.coupling(uint32_t((2 * k + 1) * n / 6), j, counters);
  EXPECT_EQ(counters[QueryType::formfactor][Counter::formfactor], set.rays.size());
  uint64_t blocked = 0;
  for (const uint8_t b : set.expected_blocked) blocked += b;
  EXPECT_GT(blocked, 0u);  // the tiny scene's primitives hide patches from one another
}

}  // namespace
}  // namespace cb
