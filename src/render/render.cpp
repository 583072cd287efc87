#include "render/render.hpp"

#include <oneapi/tbb/enumerable_thread_specific.h>
#include <oneapi/tbb/parallel_for.h>
#include <oneapi/tbb/task_arena.h>

#include <chrono>
#include <cmath>
#include <memory>

#include "core/error.hpp"
#include "core/progress.hpp"
#include "render/camera_sample.hpp"
#include "render/cone_integrator.hpp"
#include "render/distributed.hpp"
#include "render/effects_plan.hpp"
#include "render/path.hpp"
#include "render/surface.hpp"
#include "render/whitted.hpp"

namespace cb {

namespace {

constexpr int kTile = 16;
constexpr int kMaxDepthLimit = 64;

void check_settings(const RenderSettings& s) {
  if (s.width < 0 || s.height < 0) throw UsageError("render: image size must not be negative");
  if ((s.width == 0) != (s.height == 0))
    throw UsageError("render: give both width and height, or neither");
  // The Whitted and distributed tracers recurse once per level: the bound keeps the stack of a
  // worker thread safe whatever the scene.
  if (s.max_depth < 1 || s.max_depth > kMaxDepthLimit)
    throw UsageError("render: max_depth must be in 1.." + std::to_string(kMaxDepthLimit));
  if (!(s.cutoff >= 0.0f) || !std::isfinite(s.cutoff))
    throw UsageError("render: cutoff must be a finite number >= 0");
  if (s.threads < 0) throw UsageError("render: threads must not be negative");
  if (s.heat_image && !s.count)
    throw UsageError("render: the heat map needs the counting variant (count = true)");
  if (s.spp < 1) throw UsageError("render: spp must be at least 1");
  if (s.light_samples < 0) throw UsageError("render: light_samples must not be negative");
  if (s.reflection_map_width < 2) throw UsageError("render: reflection_map_width must be >= 2");
  if (s.spd && (s.integrator != IntegratorKind::whitted || s.spp != 1))
    throw UsageError("render: SPD mode is Whitted with one ray per pixel corner");
  if (s.integrator == IntegratorKind::cone && s.spp != 1)
    throw UsageError("render: the cone integrator traces one cone per pixel (spp 1, not " +
                     std::to_string(s.spp) + ")");
  if (s.diffuse_radiance && (s.integrator != IntegratorKind::whitted || s.spd))
    throw UsageError("render: a radiosity solution is rendered by the Whitted integrator, "
                     "without SPD mode");
}

// Whitted through the same pixel samples as the others (one sample: the pixel centre).
struct WhittedSampler {
  const WhittedIntegrator& integrator;
  const Camera& camera;
  // The sample's grid index lets a strategy that prepared for these eye rays (the z-buffer)
  // answer from its item buffer; it checks that the ray is the grid's own eye ray.
  EyeSample trace_eye(const CameraFrame& frame, const PixelSample& ps, QueryCounters& c) const {
    return integrator.trace_eye(camera_ray(frame, camera, false, ps), c, ps.pixel);
  }
};

// The sample grid: pixel centres, or in SPD mode the (W+1)×(H+1) pixel corners.
struct Samples {
  int nx, ny;
  std::vector<Vec3> color;
  std::vector<float> t, tests;
  std::vector<uint32_t> prim;
  std::size_t index(int x, int y) const {
    return std::size_t(y) * std::size_t(nx) + std::size_t(x);
  }
};

struct ThreadTotals {
  QueryCounters counters;
  uint64_t nonfinite = 0;
};

// No NaN or inf leaves the renderer: such a channel becomes 0 and is counted.
Vec3 sanitize(Vec3 c, uint64_t& nonfinite) {
  if (is_finite(c)) return c;
  ++nonfinite;
  for (int i = 0; i < 3; ++i)
    if (!std::isfinite(c[i])) c[i] = 0.0f;
  return c;
}

Image grey(int w, int h, const Samples& s, const std::vector<float>& values, bool spd, bool mean) {
  Image img(w, h);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      float v = values[s.index(x, y)];
      if (spd && mean)
        v = 0.25f * (values[s.index(x, y)] + values[s.index(x + 1, y)] + values[s.index(x, y + 1)] +
                     values[s.index(x + 1, y + 1)]);
      img.at(x, y) = Vec3(v);
    }
  return img;
}

// The tile loop, the same for every integrator: `integrator.trace_eye(frame, ps, counters)`.
template <class Integrator>
RenderResult render_with(const Integrator& integrator, const Strategy& strategy,
                         const RenderSettings& settings, int width, int height,
                         const Scene& scene) {
  const bool want_t = settings.depth_image || settings.prim_image;
  const uint32_t spp = uint32_t(settings.spp);

  Samples s;
  s.nx = settings.spd ? width + 1 : width;
  s.ny = settings.spd ? height + 1 : height;
  const std::size_t n = std::size_t(s.nx) * std::size_t(s.ny);
  s.color.resize(n);
  if (want_t) s.t.resize(n), s.prim.resize(n);
  if (settings.heat_image) s.tests.resize(n);
  const CameraFrame frame(scene.camera, s.nx, s.ny);
  const auto prepare_start = std::chrono::steady_clock::now();
  strategy.prepare_eye_rays(frame);
  const double prepare_ms = std::chrono::duration<double, std::milli>(
                                std::chrono::steady_clock::now() - prepare_start).count();

  const int tiles_x = (s.nx + kTile - 1) / kTile, tiles_y = (s.ny + kTile - 1) / kTile;
  std::unique_ptr<Progress> progress;
  if (settings.progress) progress = std::make_unique<Progress>("render", uint64_t(n));
  tbb::enumerable_thread_specific<ThreadTotals> totals;

  const auto render_tile = [&](int tile) {
    ThreadTotals& local = totals.local();
    const int x0 = (tile % tiles_x) * kTile, y0 = (tile / tiles_x) * kTile;
    const int x1 = std::min(x0 + kTile, s.nx), y1 = std::min(y0 + kTile, s.ny);
    for (int y = y0; y < y1; ++y)
      for (int x = x0; x < x1; ++x) {
        // The heat map's figure is the pixel's share of the thread's running total.
        const uint64_t tests_before = settings.heat_image ? local.counters.tests() : 0;
        const std::size_t i = s.index(x, y);
        Vec3 sum(0.0f);
        for (uint32_t k = 0; k < spp; ++k) {
          const PixelSample ps{x, y, uint32_t(i), k, spp};
          const EyeSample e = integrator.trace_eye(frame, ps, local.counters);
          sum += sanitize(e.color, local.nonfinite);
          if (want_t && k == 0) s.t[i] = e.t, s.prim[i] = e.prim;
        }
        s.color[i] = sum / float(spp);
        if (settings.heat_image) s.tests[i] = float(local.counters.tests() - tests_before);
      }
    if (progress) progress->advance(uint64_t(x1 - x0) * uint64_t(y1 - y0));
  };
  const int threads = settings.threads > 0 ? settings.threads : tbb::task_arena::automatic;
  tbb::task_arena arena(threads);
  arena.execute([&] { tbb::parallel_for(0, tiles_x * tiles_y, render_tile); });
  if (progress) progress->finish();

  RenderResult result;
  result.prepare_ms = prepare_ms;
  for (const ThreadTotals& t : totals) {
    result.by_query += t.counters;
    result.nonfinite += t.nonfinite;
  }
  result.image = Image(width, height);
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x)
      result.image.at(x, y) =
          settings.spd ? 0.25f * (s.color[s.index(x, y)] + s.color[s.index(x + 1, y)] +
                                  s.color[s.index(x, y + 1)] + s.color[s.index(x + 1, y + 1)])
                       : s.color[s.index(x, y)];
  if (settings.depth_image) result.depth = grey(width, height, s, s.t, settings.spd, false);
  if (settings.prim_image) {
    std::vector<float> ids(n);
    for (std::size_t i = 0; i < n; ++i) ids[i] = s.prim[i] == kNoPrim ? -1.0f : float(s.prim[i]);
    result.prim_id = grey(width, height, s, ids, settings.spd, false);
  }
  if (settings.heat_image) result.heat = grey(width, height, s, s.tests, settings.spd, true);
  return result;
}

}  // namespace

RenderResult render(const Scene& scene, const Strategy& strategy, const RenderSettings& given) {
  check_settings(given);
  const RenderSettings settings = with_spd_rules(given);
  const auto start = std::chrono::steady_clock::now();
  int width = settings.width, height = settings.height;
  if (width == 0) width = scene.camera.width, height = scene.camera.height;
  if (width <= 0 || height <= 0) throw UsageError("render: the camera has no pixels");

  EffectsPlan plan = plan_effects(scene, settings.spd);
  disable_effects(plan, settings.disabled);
  const SurfaceGeometry surfaces(scene);
  RenderResult result;
  switch (settings.integrator) {
    case IntegratorKind::whitted: {
      const WhittedIntegrator whitted(scene, surfaces, strategy, plan, settings);
      result = render_with(WhittedSampler{whitted, scene.camera}, strategy, settings, width, height, scene);
      break;
    }
    case IntegratorKind::distributed: {
      const DistributedIntegrator integrator(scene, surfaces, strategy, plan, settings);
      result = render_with(integrator, strategy, settings, width, height, scene);
      result.by_query += integrator.setup_counters();
      break;
    }
    case IntegratorKind::cone: {
      const ConeIntegrator integrator(scene, surfaces, strategy, plan, settings);
      result = render_with(integrator, strategy, settings, width, height, scene);
      break;
    }
    case IntegratorKind::path: {
      const PathIntegrator integrator(scene, surfaces, strategy, plan, settings);
      result = render_with(integrator, strategy, settings, width, height, scene);
      result.by_query += integrator.setup_counters();
      break;
    }
  }
  result.counters = result.by_query.total();
  result.render_ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  return result;
}

}  // namespace cb
