// Tests of the distributed ray tracer: Whitted at one sample without effects, one shadow ray per
// point light per hit whatever the spp, the error falling as 1/spp, importance sampling beating
// uniform sampling, thread-count independence, reflection maps, and the effect switches.
#include "render/distributed.hpp"

#include <gtest/gtest.h>

#include "core/error.hpp"
#include "render/image_error.hpp"
#include "test_scenes.hpp"

namespace cb {
namespace {

using test::add_quad;
using test::add_sphere;

RenderSettings distributed(int spp) {
  RenderSettings s;
  s.integrator = IntegratorKind::distributed;
  s.spp = spp;
  return s;
}

// A floor, a sphere above it and a square area light above that: a penumbra under the sphere.
Scene soft_shadow_scene(int light_samples = 1) {
  Scene s;
  const uint32_t floor = s.add_material(test::diffuse(Vec3(0.9f), 0.0f));
  add_quad(s, {0, 0, 0}, {1, 0, 0}, {0, 0, -1}, 4.0f, floor);
  add_sphere(s, {0, 1.0f, 0}, 0.5f, floor);
  AreaLight l;
  l.position = {-1.0f, 3.0f, -1.0f};
  l.u = {2, 0, 0};
  l.v = {0, 0, 2};
  l.color = Vec3(3.0f);
  l.samples = light_samples;
  s.area_lights.push_back(l);
  test::look(s, {0, 5, 0.01f}, {0, 0, 0}, 50.0f, 16, 16);
  return s;
}

// A glossy floor reflecting a wall of bright and dark stripes.
Scene glossy_scene() {
  Scene s;
  Material brushed = test::mirror(0.8f);
  brushed.glossy_exponent = 40.0f;
  const uint32_t floor = s.add_material(brushed);
  const uint32_t white = s.add_material(test::flat(Vec3(1.0f)));
  add_quad(s, {0, 0, 0}, {1, 0, 0}, {0, 0, -1}, 4.0f, floor);
  for (int i = -4; i < 4; i += 2)
    add_quad(s, {float(i) + 0.5f, 1.0f, -3.0f}, {1, 0, 0}, {0, 1, 0}, 0.5f, white);
  s.ambient = Vec3(1.0f);
  s.background = Vec3(0.05f);
  test::look(s, {0, 1.2f, 3}, {0, 0, -1}, 40.0f, 16, 12);
  return s;
}

TEST(Distributed, OneSampleWithoutEffectsIsWhittedExactly) {
  const Scene s = test::mixed_scene();
  const RenderResult w = test::render_brute(s, RenderSettings{});
  const RenderResult d = test::render_brute(s, distributed(1));
  test::expect_clean(d);
  EXPECT_EQ(d.image.pixels, w.image.pixels);
  EXPECT_EQ(d.counters, w.counters);
}

TEST(Distributed, OneShadowRayPerPointLightPerHitWhateverTheSpp) {
  Scene s;
  const uint32_t floor = s.add_material(test::diffuse(Vec3(0.8f)));
  add_quad(s, {0, 0, 0}, {1, 0, 0}, {0, 0, -1}, 10.0f, floor);
  s.lights.push_back({{1, 5, 1}, Vec3(1.0f), Vec3(0.0f)});
  s.lights.push_back({{-2, 4, 0}, Vec3(0.5f), Vec3(0.0f)});
  test::look(s, {0, 3, 0.01f}, {0, 0, 0}, 40.0f, 8, 8);
  for (int spp : {1, 4, 9}) {
    const RenderResult r = test::render_brute(s, distributed(spp));
    EXPECT_EQ(r.counters[Counter::eye], uint64_t(64 * spp));
    EXPECT_EQ(r.counters[Counter::eye_hit], uint64_t(64 * spp));
    EXPECT_EQ(r.counters[Counter::shadow], 2 * r.counters[Counter::eye_hit]);
    EXPECT_EQ(r.counters[Counter::light_sample] + r.counters[Counter::glossy], 0u);
  }
}

TEST(Distributed, SoftShadowErrorHalvesWhenSppDoubles) {
  // Independent light samples (4 per hit, beyond the eye hit's strata they are jittered) on the
  // penumbra: MSE ∝ 1/spp. Stratification over the pixel can only make it fall faster, so
  // each doubling must multiply the MSE by 0.5 within [0.3, 0.65].
  const Scene s = soft_shadow_scene(4);
  RenderSettings ref = distributed(1024);
  const Image reference = test::render_brute(s, ref).image;
  double previous = 0.0;
  for (int spp : {4, 8, 16}) {
    const RenderResult r = test::render_brute(s, distributed(spp));
    EXPECT_GT(r.counters[Counter::light_sample], 0u);
    const double mse = std::pow(image_error(r.image, reference).rmse, 2.0);
    if (previous > 0.0) {
      EXPECT_GT(mse / previous, 0.3) << spp;
      EXPECT_LT(mse / previous, 0.65) << spp;
    }
    previous = mse;
  }
}

TEST(Distributed, ImportanceSamplingBeatsUniformAtEqualSpp) {
  const Scene s = glossy_scene();
  const Image reference = test::render_brute(s, distributed(1024)).image;
  RenderSettings uniform = distributed(16);
  uniform.uniform_lobes = true;
  const RenderResult u = test::render_brute(s, uniform);
  const RenderResult i = test::render_brute(s, distributed(16));
  // Equal eye samples; uniform sampling even traces fewer rays (those outside the lobe get
  // weight 0 and none), so its larger error is not for want of rays.
  EXPECT_EQ(u.counters[Counter::eye], i.counters[Counter::eye]);
  EXPECT_GT(i.counters[Counter::glossy], 0u);
  EXPECT_LE(u.counters[Counter::glossy], i.counters[Counter::glossy]);
  const double e_u = image_error(u.image, reference).rmse,
               e_i = image_error(i.image, reference).rmse;
  EXPECT_LT(2.0 * e_i, e_u) << "importance " << e_i << " uniform " << e_u;
}

TEST(Distributed, IdenticalForAnyThreadCount) {
  Scene s = soft_shadow_scene(2);
  Material brushed = test::mirror(0.5f);
  brushed.kd = 0.5f;
  brushed.glossy_exponent = 30.0f;
  s.materials[0] = brushed;
  s.camera.aperture = 0.3f;
  s.camera.focal_distance = 4.0f;
  RenderSettings one = distributed(4), two = distributed(4);
  one.threads = 1;
  two.threads = 2;
  const RenderResult a = test::render_brute(s, one), b = test::render_brute(s, two);
  EXPECT_EQ(a.image.pixels, b.image.pixels);
  EXPECT_EQ(a.counters, b.counters);
  EXPECT_GT(a.counters[Counter::glossy], 0u);
}

TEST(Distributed, DisabledEffectsFallBackToTheirSimpleForm) {
  Scene s = soft_shadow_scene(4);
  RenderSettings hard = distributed(1);
  hard.disabled = {"area_light"};
  const RenderResult r = test::render_brute(s, hard);
  // One light sample per hit, at the light's centre: a hard shadow.
  EXPECT_EQ(r.counters[Counter::light_sample], r.counters[Counter::eye_hit]);
  hard.disabled = {"motion_blur"};
  EXPECT_THROW(test::render_brute(s, hard), UsageError);
}

TEST(Distributed, ReflectionMapReplacesMirrorRays) {
  Scene s = test::mixed_scene();
  s.materials[2] = test::diffuse(Vec3(0.5f));  // only the chrome sphere reflects
  const RenderResult traced = test::render_brute(s, distributed(1));
  s.materials[1].reflection_map = "baked";
  RenderSettings settings = distributed(1);
  settings.reflection_map_width = 32;
  const RenderResult mapped = test::render_brute(s, settings);
  settings.spp = 4;
  const RenderResult mapped4 = test::render_brute(s, settings);
  test::expect_clean(mapped);
  // The only reflection rays left are the bake's (32 × 16 texels, some passing through the
  // sphere first), whatever the spp; the render itself traces none.
  EXPECT_GT(traced.counters[Counter::reflection], 0u);
  EXPECT_GE(mapped.counters[Counter::reflection], 32u * 16u);
  EXPECT_LE(mapped.counters[Counter::reflection], 2u * 32u * 16u);
  EXPECT_EQ(mapped4.counters[Counter::reflection], mapped.counters[Counter::reflection]);
  // An approximation: close to the traced image, not equal to it.
  const double rmse = image_error(mapped.image, traced.image).rmse;
  EXPECT_GT(rmse, 0.0);
  EXPECT_LT(rmse, 0.1);
  settings.disabled = {"reflection_map"};
  settings.spp = 1;
  EXPECT_EQ(test::render_brute(s, settings).image.pixels, traced.image.pixels);
}

}  // namespace
}  // namespace cb
