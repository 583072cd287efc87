#include "harness/ray_sets.hpp"

#include <map>
#include <thread>

#include "core/error.hpp"
#include "gen/random.hpp"
#include "io/scene_limits.hpp"
#include "radiosity/form_factors.hpp"
#include "render/pixel_cone.hpp"
#include "render/spawn.hpp"
#include "render/surface.hpp"
#include "render/whitted.hpp"
#include "scene/camera.hpp"

namespace cb {
namespace {

int all_threads() { return int(std::max(1u, std::thread::hardware_concurrency())); }

RaySet eye_rays(const Scene& scene, int width, int height, const Strategy& reference) {
  RaySet set;
  set.query = Query::closest;
  set.ray_type = Counter::eye;
  const CameraFrame frame(scene.camera, width, height);
  set.rays.reserve(std::size_t(width) * height);
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) set.rays.push_back(frame.eye_ray(float(x), float(y)));
  TraceBuffers out;
  trace_timed(reference, set, all_threads(), out);
  set.expected_hits = std::move(out.hits);
  return set;
}

// Calls visit(i, surface point) for every eye ray i that hit, in ray order.
template <class Visit>
void for_each_eye_hit(const SurfaceGeometry& geometry, const RaySet& eye, Visit&& visit) {
  for (std::size_t i = 0; i < eye.rays.size(); ++i) {
    const Hit& h = eye.expected_hits[i];
    if (h.found()) visit(i, geometry.at(eye.rays[i], h));
  }
}

RaySet shadow_rays(const Scene& scene, const SurfaceGeometry& geometry, const RaySet& eye) {
  RaySet set;
  set.query = Query::any;
  set.ray_type = Counter::shadow;
  for_each_eye_hit(geometry, eye, [&](std::size_t, const SurfacePoint& sp) {
    for (const PointLight& light : scene.lights) {
      // A light behind the surface (as the eye sees it) casts no shadow ray, as in SPD.
      if (glm::dot(light.position - sp.p, sp.nf) <= 0.0f) continue;
      set.rays.push_back(spawn_ray_to(sp, light.position));
    }
  });
  return set;
}

RaySet diffuse_rays(const SurfaceGeometry& geometry, const RaySet& eye, const WorkloadSpec& w) {
  RaySet set;
  set.query = Query::closest;
  set.ray_type = Counter::diffuse;
  for_each_eye_hit(geometry, eye, [&](std::size_t i, const SurfacePoint& sp) {
    for (int s = 0; s < w.samples; ++s)
      set.rays.push_back(spawn_ray(sp, cosine_direction(sp.nf, w.seed, i, uint64_t(s))));
  });
  return set;
}

// One mirror ray per eye-ray hit, about the shading normal on the eye's side, whatever the
// material: the rays a scene of mirrors would reflect, on every scene.
RaySet reflection_rays(const SurfaceGeometry& geometry, const RaySet& eye) {
  RaySet set;
  set.query = Query::closest;
  set.ray_type = Counter::reflection;
  for_each_eye_hit(geometry, eye, [&](std::size_t i, const SurfacePoint& sp) {
    set.rays.push_back(spawn_ray(sp, reflect_dir(glm::normalize(eye.rays[i].dir), sp.ns)));
  });
  return set;
}

// The visibility rays of progressive radiosity's first shots: from each of `shots` patches,
// spread evenly over the mesh, to every other patch, the rays radiosity's coupling traces.
RaySet formfactor_rays(const Scene& scene, const WorkloadSpec& w) {
  MeshOptions options;
  options.patches = uint32_t(w.patches);
  options.max_patches = uint32_t(SceneLimits{}.max_pixels);
  const Mesh mesh = mesh_scene(scene, options);
  const std::size_t n = mesh.patches.size();
  const std::size_t shots = std::min<std::size_t>(std::size_t(w.shots), n);
  if (const uint64_t cap = SceneLimits{}.max_pixels; uint64_t(shots) * n * uint64_t(w.samples) > cap)
    throw InputError("workload " + w.name + ": " + std::to_string(shots) + " shots x " +
                     std::to_string(n) + " patches x " + std::to_string(w.samples) +
                     " samples is past the ray-set limit of " + std::to_string(cap));
  RaySet set;
  set.query = Query::any;
  set.ray_type = Counter::formfactor;
  std::vector<PairSample> samples;
  for (std::size_t k = 0; k < shots; ++k) {
    const uint32_t shooter = uint32_t((2 * k + 1) * n / (2 * shots));
    for (uint32_t j = 0; j < n; ++j) {
      pair_samples(mesh, shooter, j, uint32_t(w.samples), samples);
      for (const PairSample& sample : samples)
        if (sample.ray) set.rays.push_back(pair_ray(sample));
    }
  }
  return set;
}

// One cone per pixel (render/pixel_cone.hpp), the cone integrator's eye cones.
RaySet cone_set(const Scene& scene, const WorkloadSpec& w, const Strategy& reference) {
  RaySet set;
  set.query = Query::cone;
  set.ray_type = Counter::cone;
  const CameraFrame frame(scene.camera, w.width, w.height);
  set.cones.reserve(std::size_t(w.width) * w.height);
  try {
    for (int y = 0; y < w.height; ++y)
      for (int x = 0; x < w.width; ++x) set.cones.push_back(pixel_cone(frame, x, y, w.spread));
  } catch (const UsageError& e) {
    throw UsageError("workload " + w.name + ": " + e.what());
  }
  TraceBuffers out;
  trace_timed(reference, set, all_threads(), out);
  set.expected_fragments = std::move(out.fragments);
  return set;
}

RaySet render_set(const Scene& scene, const WorkloadSpec& w, const Strategy& reference) {
  RaySet set;
  RenderSettings settings;
  settings.width = w.width;
  settings.height = w.height;
  settings.spd = w.type == WorkloadType::spd;
  if (w.type == WorkloadType::cone_render) settings.integrator = IntegratorKind::cone;
  if (w.type == WorkloadType::whitted || w.type == WorkloadType::cone_render) {
    settings.max_depth = w.max_depth;
    settings.cutoff = float(w.cutoff);
  }
  settings.progress = false;
  set.render = settings;
  set.scene = &scene;
  TraceBuffers out;
  trace_timed(reference, set, all_threads(), out);
  set.expected_rays = out.render_counters;
  return set;
}

void fill_reference(RaySet& set, const Strategy& reference) {
  TraceBuffers out;
  trace_timed(reference, set, all_threads(), out);
  set.expected_hits = std::move(out.hits);
  set.expected_blocked = std::move(out.blocked);
}

}  // namespace

Vec3 cosine_direction(Vec3 n, uint64_t seed, uint64_t pixel, uint64_t sample) {
  // Malley's method: a uniform point on the unit disk (by rejection, so no sin/cos whose
  // rounding varies between libms) lifted to the hemisphere.
  float x = 0.0f, y = 0.0f;
  for (uint64_t attempt = 0; attempt < 64; ++attempt) {
    const uint64_t key = (sample << 8 | attempt) * 2;
    const float u = float(2.0 * gen::hash_uniform(seed, pixel, key) - 1.0);
    const float v = float(2.0 * gen::hash_uniform(seed, pixel, key + 1) - 1.0);
    if (u * u + v * v < 1.0f) {
      x = u, y = v;
      break;
    }
  }
  const float z = std::sqrt(std::fmax(0.0f, 1.0f - x * x - y * y));
  // Duff et al. 2017: an orthonormal basis from one unit vector, stable for every direction.
  const float sign = std::copysign(1.0f, n.z);
  const float a = -1.0f / (sign + n.z);
  const float b = n.x * n.y * a;
  const Vec3 t1(1.0f + sign * n.x * n.x * a, sign * b, -sign * n.x);
  const Vec3 t2(b, sign + n.y * n.y * a, -n.y);
  return glm::normalize(x * t1 + y * t2 + z * n);
}

std::vector<RaySet> make_ray_sets(const std::vector<WorkloadSpec>& workloads, const Scene& scene,
                                  const Strategy& reference) {
  const SurfaceGeometry geometry(scene);
  std::map<std::pair<int, int>, RaySet> eye_by_resolution;
  auto eye_at = [&](int w, int h) -> const RaySet& {
    auto it = eye_by_resolution.find({w, h});
    if (it == eye_by_resolution.end())
      it = eye_by_resolution.emplace(std::pair{w, h}, eye_rays(scene, w, h, reference)).first;
    return it->second;
  };
  std::vector<RaySet> out;
  for (const WorkloadSpec& w : workloads) {
    RaySet set;
    switch (w.type) {
      case WorkloadType::eye: set = eye_at(w.width, w.height); break;
      case WorkloadType::shadow:
        set = shadow_rays(scene, geometry, eye_at(w.width, w.height));
        fill_reference(set, reference);
        break;
      case WorkloadType::diffuse:
        set = diffuse_rays(geometry, eye_at(w.width, w.height), w);
        fill_reference(set, reference);
        break;
      case WorkloadType::reflection:
        set = reflection_rays(geometry, eye_at(w.width, w.height));
        fill_reference(set, reference);
        break;
      case WorkloadType::formfactor:
        set = formfactor_rays(scene, w);
        fill_reference(set, reference);
        break;
      case WorkloadType::whitted:
      case WorkloadType::cone_render:
      case WorkloadType::spd: set = render_set(scene, w, reference); break;
      case WorkloadType::cone: set = cone_set(scene, w, reference); break;
    }
    set.name = w.name;
    out.push_back(std::move(set));
  }
  return out;
}

}  // namespace cb
