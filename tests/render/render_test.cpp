// Tests of the render driver: counts identical for every thread count and run, SPD corner
// sampling (513×513-style grids, four corners averaged), the extra outputs (depth, primitive
// id, heat map summing to the strategy's tests), the non-counting variant, and bad settings.
#include "render/render.hpp"

#include <gtest/gtest.h>

#include "core/error.hpp"
#include "test_scenes.hpp"

namespace cb {
namespace {

TEST(Render, SpdCountsIdenticalAcrossThreadCountsAndRuns) {
  const Scene s = test::mixed_scene();
  RenderSettings rs;
  rs.spd = true;
  rs.width = rs.height = 40;  // 41×41 corner rays in 9 tiles
  rs.threads = 1;
  const RenderResult first = test::render_brute(s, rs);
  test::expect_clean(first);
  EXPECT_EQ(first.counters[Counter::eye], 41u * 41u);  // corners
  for (const Counter c : {Counter::eye_hit, Counter::shadow, Counter::reflection,
                          Counter::refraction, Counter::prim_sphere, Counter::prim_polygon})
    EXPECT_GT(first.counters[c], 0u) << counter_name(c).name;
  for (const int threads : {1, 2, 4, 0}) {
    rs.threads = threads;
    for (int run = 0; run < 2; ++run) {
      const RenderResult r = test::render_brute(s, rs);
      EXPECT_EQ(r.counters, first.counters) << threads << " threads, run " << run;
      EXPECT_EQ(r.image.pixels, first.image.pixels) << threads;
    }
  }
}

TEST(Render, SpdPixelsAverageTheirFourCorners) {
  // One light of intensity sqrt(1)/2 and ambient 1/2: the SPD overrides change nothing, so the
  // SPD image must be the corner average of a plain render through the same (W+1)×(H+1) rays.
  Scene s = test::mixed_scene();
  s.lights.resize(1);
  s.lights[0].color = Vec3(0.5f);
  s.ambient = Vec3(0.5f);
  RenderSettings spd;
  spd.spd = true;
  spd.width = 10;
  spd.height = 7;
  RenderSettings plain;
  plain.width = 11;
  plain.height = 8;
  const RenderResult a = test::render_brute(s, spd);
  const RenderResult b = test::render_brute(s, plain);
  ASSERT_EQ(a.image.width, 10);
  ASSERT_EQ(a.image.height, 7);
  EXPECT_EQ(a.counters, b.counters);  // the same rays, traced once each
  for (int y = 0; y < 7; ++y)
    for (int x = 0; x < 10; ++x) {
      const Vec3 want = 0.25f * (b.image.at(x, y) + b.image.at(x + 1, y) +
                                 b.image.at(x, y + 1) + b.image.at(x + 1, y + 1));
      EXPECT_EQ(a.image.at(x, y), want) << x << "," << y;
    }
}

TEST(Render, SizeDefaultsToCameraOrSpd512) {
  Scene s;
  s.camera.width = 6;
  s.camera.height = 4;
  RenderSettings rs;
  RenderResult r = test::render_brute(s, rs);  // empty scene: background only
  EXPECT_EQ(r.image.width, 6);
  EXPECT_EQ(r.image.height, 4);
  EXPECT_EQ(r.counters[Counter::eye], 24u);
  EXPECT_EQ(r.counters[Counter::eye_hit], 0u);
  rs.spd = true;
  r = test::render_brute(s, rs);
  EXPECT_EQ(r.image.width, 512);
  EXPECT_EQ(r.counters[Counter::eye], 513u * 513u);
}

TEST(Render, ExtraOutputs) {
  const Scene s = test::mixed_scene();
  RenderSettings rs;
  rs.depth_image = rs.prim_image = rs.heat_image = true;
  const RenderResult r = test::render_brute(s, rs);
  test::expect_clean(r);
  ASSERT_TRUE(r.depth && r.prim_id && r.heat);
  EXPECT_EQ(r.depth->width, 24);
  EXPECT_EQ(r.heat->height, 24);
  double heat_sum = 0.0;
  uint64_t hits = 0;
  for (std::size_t i = 0; i < r.image.pixels.size(); ++i) {
    const float id = r.prim_id->pixels[i].x, t = r.depth->pixels[i].x;
    EXPECT_EQ(id < 0.0f, t < 0.0f);  // both say "miss" together
    if (id >= 0.0f) {
      ++hits;
      EXPECT_LT(id, float(s.primitive_count()));
      EXPECT_GT(t, s.camera.hither);
    }
    // Brute force tests every primitive with every ray: at least that for the eye ray.
    EXPECT_GE(r.heat->pixels[i].x, float(s.primitive_count()));
    heat_sum += r.heat->pixels[i].x;
  }
  EXPECT_EQ(hits, r.counters[Counter::eye_hit]);
  EXPECT_EQ(uint64_t(heat_sum), r.counters.prim_tests() + r.counters.bound_tests());
  EXPECT_FALSE(test::render_brute(s, RenderSettings{}).heat);  // only when asked
}

TEST(Render, NonCountingVariantTracesTheSameRays) {
  const Scene s = test::mixed_scene();
  RenderSettings rs;
  const RenderResult counted = test::render_brute(s, rs);
  rs.count = false;
  const RenderResult timed = test::render_brute(s, rs);
  EXPECT_EQ(timed.image.pixels, counted.image.pixels);
  EXPECT_EQ(timed.counters.rays(), counted.counters.rays());
  for (const Counter c : {Counter::eye, Counter::eye_hit, Counter::shadow, Counter::reflection,
                          Counter::refraction})
    EXPECT_EQ(timed.counters[c], counted.counters[c]);
  EXPECT_EQ(timed.counters.prim_tests(), 0u);
  EXPECT_GT(counted.counters.prim_tests(), 0u);
}

TEST(Render, BadSettingsAreUsageErrors) {
  const Scene s = test::mixed_scene();
  const auto bad = [&](auto edit) {
    RenderSettings rs;
    edit(rs);
    EXPECT_THROW(test::render_brute(s, rs), UsageError);
  };
  bad([](RenderSettings& r) { r.width = -1; r.height = 5; });
  bad([](RenderSettings& r) { r.width = 5; });
  bad([](RenderSettings& r) { r.max_depth = 0; });
  bad([](RenderSettings& r) { r.cutoff = -0.1f; });
  bad([](RenderSettings& r) { r.cutoff = std::nanf(""); });
  bad([](RenderSettings& r) { r.threads = -2; });
  bad([](RenderSettings& r) { r.heat_image = true; r.count = false; });
}

}  // namespace
}  // namespace cb

namespace cb {
namespace {

// Issue 5: the renderer hands its sample grid to the strategy; with the z-buffer the render
// must be the bvh render, pixel for pixel and ray for ray, in both sampling modes.
TEST(Render, ZBufferRenderEqualsBvhRender) {
  const Scene s = test::mixed_scene();
  const PrimitiveSet prims(s);
  const auto bvh = make_strategy("bvh", nullptr, prims);
  for (const bool spd : {false, true})
    for (const char* coverage : {"exact", "conservative"}) {
      const auto zb = make_strategy("zbuffer", {{"coverage", coverage}}, prims);
      RenderSettings rs;
      rs.spd = spd;
      rs.width = rs.height = 48;
      rs.progress = false;
      rs.prim_image = rs.depth_image = true;
      const RenderResult a = render(s, *bvh, rs), b = render(s, *zb, rs);
      EXPECT_EQ(a.image.pixels, b.image.pixels) << spd << coverage;
      EXPECT_EQ(a.depth->pixels, b.depth->pixels) << spd << coverage;
      EXPECT_EQ(a.prim_id->pixels, b.prim_id->pixels) << spd << coverage;
      for (const Counter c : {Counter::eye, Counter::eye_hit, Counter::shadow,
                              Counter::reflection, Counter::refraction})
        EXPECT_EQ(a.counters[c], b.counters[c]) << counter_name(c).name;
      EXPECT_EQ(b.counters[Counter::eye], uint64_t(spd ? 49 * 49 : 48 * 48));
      EXPECT_LT(b.counters[Counter::fallback], b.counters[Counter::eye] / 4);
      EXPECT_GT(b.counters[Counter::fragment], 0u);
      EXPECT_GE(b.prepare_ms, 0.0);
      EXPECT_EQ(a.counters[Counter::fallback] + a.counters[Counter::fragment], 0u);
    }
}

}  // namespace
}  // namespace cb
