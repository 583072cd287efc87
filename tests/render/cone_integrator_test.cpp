// The cone integrator: a fully covered pixel is the Whitted pixel; edges, and edges a mirror
// shows, come out antialiased, closer to a 256-sample reference than one ray per pixel; shadow
// cones give soft shadows; the coverage-fraction rule's error on a shared edge is there and
// bounded; cones are counted as cones (no eye, reflection or refraction rays), the same on any
// thread count; and what it cannot do is refused in one line.
#include "render/cone_integrator.hpp"

#include <gtest/gtest.h>

#include "core/error.hpp"
#include "render/image_error.hpp"
#include "test_scenes.hpp"

namespace cb {
namespace {

using test::add_quad;

RenderSettings cones() {
  RenderSettings s;
  s.integrator = IntegratorKind::cone;
  return s;
}

RenderSettings whitted(int spp) {
  RenderSettings s;
  s.spp = spp;
  return s;
}

// A flat white square (shows its colour exactly under ambient 1) on black, its edges crossing
// the view at an angle.
Scene square_scene(float angle) {
  Scene s;
  const uint32_t white = s.add_material(test::flat(Vec3(1.0f)));
  const Vec3 a(std::cos(angle), std::sin(angle), 0.0f), b(-std::sin(angle), std::cos(angle), 0.0f);
  add_quad(s, {0.3f, -0.2f, 0.0f}, a, b, 1.0f, white, Side::both);
  s.ambient = Vec3(1.0f);
  s.background = Vec3(0.0f);
  test::look(s, {0, 0, 4}, {0, 0, 0}, 45.0f, 24, 24);
  return s;
}

TEST(ConeIntegrator, AFullyCoveredPixelIsTheWhittedPixel) {
  const Scene s = square_scene(0.3f);
  const RenderResult c = test::render_brute(s, cones());
  const RenderResult w = test::render_brute(s, whitted(1));
  test::expect_clean(c);
  int full = 0;
  for (std::size_t i = 0; i < c.image.pixels.size(); ++i) {
    // Pixels well inside the square: the cone is all square.
    if (w.image.pixels[i].x == 1.0f && c.image.pixels[i].x > 0.999f) {
      ++full;
      EXPECT_NEAR(c.image.pixels[i].x, 1.0f, 1e-5f);
    }
  }
  EXPECT_GT(full, 100);
}

TEST(ConeIntegrator, EdgesAreAntialiasedCloserToTheReferenceThanOneRayPerPixel) {
  const Scene s = square_scene(0.3f);
  const RenderResult reference = test::render_brute(s, whitted(256));
  const ImageError one_ray = image_error(test::render_brute(s, whitted(1)).image, reference.image);
  const RenderResult c = test::render_brute(s, cones());
  const ImageError cone = image_error(c.image, reference.image);
  int partial = 0;
  for (const Vec3& p : c.image.pixels) partial += p.x > 0.02f && p.x < 0.98f;
  EXPECT_GT(partial, 20);  // the edge pixels take values between the two sides
  // The cone's cross-section is the disc of the pixel's area, the reference's filter the
  // square pixel: close, not equal.
  EXPECT_LT(cone.rmse, 0.1 * one_ray.rmse) << cone.rmse << " vs " << one_ray.rmse;
  EXPECT_LT(cone.worst, 0.05);
}

// Two flat squares of one colour meeting along an edge that crosses a pixel's cone: the truth
// is that colour, the coverage-fraction rule composites 1 - (1 - a)(1 - b) < 1 for a + b = 1,
// at worst 0.75 (a = b = 1/2). The error is the rule's (docs/cone-tracing.md).
TEST(ConeIntegrator, TheCoverageFractionRuleLeaksAtASharedEdgeByAtMostAQuarter) {
  Scene s;
  const uint32_t white = s.add_material(test::flat(Vec3(1.0f)));
  add_quad(s, {-1.0f, 0.0f, 0.0f}, {1, 0, 0}, {0, 1, 0}, 1.0f, white, Side::both);
  add_quad(s, {1.0f, 0.0f, 0.0f}, {1, 0, 0}, {0, 1, 0}, 1.0f, white, Side::both);
  s.ambient = Vec3(1.0f);
  test::look(s, {0.001f, 0, 4}, {0.001f, 0, 0}, 20.0f, 7, 7);  // x = 0 runs through column 3
  const RenderResult c = test::render_brute(s, cones());
  float least = 1.0f;
  for (int y = 0; y < 7; ++y) least = std::min(least, c.image.at(3, y).x);
  EXPECT_LT(least, 0.99f);   // the leak is there ...
  EXPECT_GE(least, 0.75f - 1e-4f);  // ... and bounded by the rule
  for (int y = 0; y < 7; ++y) EXPECT_NEAR(c.image.at(0, y).x, 1.0f, 1e-5f);
}

// A mirror floor seen from above shows a white square standing behind it: the reflection cones
// keep the square's reflected edges antialiased as the eye cones keep direct edges.
TEST(ConeIntegrator, ReflectionConesAntialiasWhatAMirrorShows) {
  Scene s;
  const uint32_t white = s.add_material(test::flat(Vec3(1.0f)));
  Material m = test::mirror(1.0f);
  m.ka = 0.0f;
  const uint32_t mirror = s.add_material(m);
  add_quad(s, {0, 0, 0}, {1, 0, 0}, {0, 0, -1}, 20.0f, mirror);
  const float angle = 0.35f;
  add_quad(s, {0.2f, 1.5f, -4.0f}, {std::cos(angle), std::sin(angle), 0.0f},
           {-std::sin(angle), std::cos(angle), 0.0f}, 0.8f, white, Side::both);
  s.ambient = Vec3(1.0f);
  test::look(s, {0, 1.0f, 2.0f}, {0, 0, -3.0f}, 30.0f, 24, 24);
  const RenderResult reference = test::render_brute(s, whitted(256));
  const RenderResult c = test::render_brute(s, cones());
  test::expect_clean(c);
  EXPECT_GT(c.counters[Counter::cone], 24u * 24u);  // the mirror's cones
  EXPECT_EQ(c.counters[Counter::reflection], 0u);   // ... and no mirror rays
  const double cone = image_error(c.image, reference.image).rmse;
  const double one_ray = image_error(test::render_brute(s, whitted(1)).image, reference.image).rmse;
  EXPECT_LT(cone, 0.3 * one_ray) << cone << " vs " << one_ray;
}

// A sphere over a floor under a square area light: one shadow cone per shading point gives a
// penumbra, the light's share its occluders leave uncovered, about as close to 256 samples per
// pixel as one pixel sample with the light's 16 shadow rays (approximate: the disc rule
// underestimates a ball seen wide and off the cone's axis, and the cone is round where the
// light is square; docs/cone-tracing.md).
Scene soft_shadow_scene(bool sphere) {
  Scene s;
  const uint32_t floor = s.add_material(test::diffuse(Vec3(0.9f), 0.0f));
  add_quad(s, {0, 0, 0}, {1, 0, 0}, {0, 0, -1}, 4.0f, floor);
  if (sphere) test::add_sphere(s, {0, 1.0f, 0}, 0.5f, floor);
  AreaLight l;
  l.position = {-1.0f, 3.0f, -1.0f};
  l.u = {2, 0, 0};
  l.v = {0, 0, 2};
  l.color = Vec3(3.0f);
  s.area_lights.push_back(l);
  test::look(s, {0, 5, 0.01f}, {0, 0, 0}, 50.0f, 24, 24);
  return s;
}

TEST(ConeIntegrator, ShadowConesGiveSoftShadows) {
  const Scene s = soft_shadow_scene(true);
  RenderSettings distributed;
  distributed.integrator = IntegratorKind::distributed;
  distributed.spp = 256;
  const RenderResult reference = test::render_brute(s, distributed);
  distributed.spp = 1;  // and the light's 16 samples per hit
  const RenderResult rays = test::render_brute(s, distributed);
  const RenderResult c = test::render_brute(s, cones());
  const RenderResult unshadowed = test::render_brute(soft_shadow_scene(false), cones());
  test::expect_clean(c);
  EXPECT_EQ(c.counters[Counter::light_sample], 0u);  // the light is seen by cones only
  EXPECT_GT(c.counters[Counter::cone], 2u * 24u * 24u);
  // Floor pixels the sphere shades in part: darker than without it, not black.
  int penumbra = 0;
  for (int y = 0; y < 24; ++y)
    for (int x = 0; x < 24; ++x) {
      const float with = c.image.at(x, y).x, without = unshadowed.image.at(x, y).x;
      const float ref = reference.image.at(x, y).x;
      if (ref < 0.9f * without && ref > 0.2f * without) {  // the reference's penumbra
        ++penumbra;
        EXPECT_LT(with, 0.97f * without) << x << " " << y;
        EXPECT_GT(with, 0.1f * without) << x << " " << y;
      }
    }
  EXPECT_GT(penumbra, 10);
  const double cone = image_error(c.image, reference.image).rmse;
  const double ray = image_error(rays.image, reference.image).rmse;
  EXPECT_LT(cone, 1.5 * ray) << cone << " vs " << ray;
}

TEST(ConeIntegrator, ConesAreCountedAsConesTheSameOnAnyThreadCount) {
  const Scene s = test::mixed_scene();
  RenderSettings one = cones(), two = cones();
  one.threads = 1, two.threads = 2;
  const RenderResult a = test::render_brute(s, one);
  const RenderResult b = test::render_brute(s, two);
  test::expect_clean(a);
  EXPECT_EQ(a.counters, b.counters);
  EXPECT_EQ(a.image.pixels, b.image.pixels);
  EXPECT_EQ(a.counters[Counter::eye], 0u);  // a ray type that cannot occur reads zero
  EXPECT_EQ(a.counters[Counter::eye_hit], 0u);
  EXPECT_GT(a.counters[Counter::shadow], 0u);
  // Mirrors and glass spawn cones, not rays: more cones than pixels, no reflection or
  // refraction rays.
  EXPECT_GT(a.counters[Counter::cone], 24u * 24u);
  EXPECT_EQ(a.counters[Counter::reflection], 0u);
  EXPECT_EQ(a.counters[Counter::refraction], 0u);
  EXPECT_GT(a.by_query[QueryType::cone].prim_tests(), 0u);
  // Near the reference where one ray per pixel is: its shading is Whitted's.
  const RenderResult reference = test::render_brute(s, whitted(64));
  const double cone = image_error(a.image, reference.image).rmse;
  const double one_ray = image_error(test::render_brute(s, whitted(1)).image, reference.image).rmse;
  EXPECT_LT(cone, 0.9 * one_ray) << cone << " vs " << one_ray;
}

TEST(ConeIntegrator, WhatItCannotDoIsRefusedInOneLine) {
  const Scene s = test::mixed_scene();
  RenderSettings two = cones();
  two.spp = 2;
  try {
    test::render_brute(s, two);
    FAIL();
  } catch (const UsageError& e) {
    EXPECT_NE(std::string(e.what()).find("one cone per pixel"), std::string::npos) << e.what();
  }
  RenderSettings spd = cones();
  spd.spd = true;
  EXPECT_THROW(test::render_brute(s, spd), UsageError);
#ifdef CB_HAVE_EMBREE
  const PrimitiveSet prims(s);
  const auto embree = make_strategy("embree", nullptr, prims);
  RenderSettings c = cones();
  c.progress = false;
  try {
    render(s, *embree, c);
    FAIL();
  } catch (const UsageError& e) {
    EXPECT_NE(std::string(e.what()).find("does not answer cone queries"), std::string::npos)
        << e.what();
  }
#endif
}

}  // namespace
}  // namespace cb
