#include "render/whitted.hpp"

#include <algorithm>
#include <cmath>

#include "render/direct_light.hpp"
#include "render/spawn.hpp"

namespace cb {

bool refract_dir(Vec3 d, Vec3 n, float eta, Vec3& out) {
  const float cos_i = std::clamp(-glm::dot(d, n), 0.0f, 1.0f);
  const float sin2_t = eta * eta * std::max(0.0f, 1.0f - cos_i * cos_i);
  if (sin2_t >= 1.0f) return false;
  const float cos_t = std::sqrt(1.0f - sin2_t);
  out = glm::normalize(eta * d + (eta * cos_i - cos_t) * n);
  return true;
}

WhittedIntegrator::WhittedIntegrator(const Scene& scene, const SurfaceGeometry& surfaces,
                                     const Strategy& strategy, const EffectsPlan& plan,
                                     const RenderSettings& settings)
    : IntegratorBase(scene, surfaces, strategy, plan, settings),
      spd_(settings.spd),
      cutoff_(with_spd_rules(settings).cutoff),
      lights_(scene.lights),
      ambient_(scene.ambient),
      diffuse_(settings.diffuse_radiance) {
  if (spd_ && !lights_.empty()) {
    // SPD's suggested relative intensity for each of the L lights and for the ambient term.
    const float n = float(lights_.size());
    const float intensity = std::sqrt(n) / (2.0f * n);
    for (PointLight& l : lights_) l.color = Vec3(intensity);
    ambient_ = Vec3(intensity);
  }
}

EyeSample WhittedIntegrator::trace_eye(const Ray& ray, QueryCounters& counters,
                                       uint32_t sample) const {
  EyeSample out;
  Counters& eye = counters.start(QueryType::eye);
  Hit hit;
  const bool found = sample == kNoSample ? tracer_.intersect(ray, hit, eye)
                                         : tracer_.intersect_eye(sample, ray, hit, eye);
  if (!found) {
    out.color = scene_.background;
    return out;
  }
  record_eye_hit(out, hit, counters);
  out.color = shade(ray, hit, Path{1, 1.0f}, counters);
  return out;
}

Vec3 WhittedIntegrator::trace(const Ray& ray, QueryType kind, Path path,
                              QueryCounters& counters) const {
  Hit hit;
  if (!tracer_.intersect(ray, hit, counters.start(kind))) return scene_.background;
  return shade(ray, hit, path, counters);
}

bool WhittedIntegrator::spawn_allowed(Path path, float k) const {
  if (path.depth >= max_depth_) return false;
  return spd_ || !(path.weight * k < cutoff_);
}

Vec3 WhittedIntegrator::shade(const Ray& ray, const Hit& hit, Path path,
                              QueryCounters& counters) const {
  const auto [s, m, d] = shading(ray, hit);
  const Vec3 n = s.ns;
  const Vec3 v = -d;

  Vec3 color(0.0f);
  const ShadowContext shadows{scene_, surfaces_, tracer_, plan_.transmissive_shadows};
  if (diffuse_) {
    // Radiosity's second pass: the solution holds the diffuse light (direct, interreflected
    // and emitted); point lights add only their highlights.
    color = diffuse_->radiance(s, hit);
    if (m.ks > 0.0f) {
      Material highlight_only = m;
      highlight_only.kd = 0.0f;
      add_point_lights(shadows, lights_, plan_.shadow, s, highlight_only, v, color, counters);
    }
  } else {
    color = m.ka * ambient_ * m.color;
    add_point_lights(shadows, lights_, plan_.shadow, s, m, v, color, counters);
  }

  if (!m.raytrace) return color;  // selective ray tracing: local illumination only

  const auto [reflect, refract, reflect_k, refracted] =
      specular_children(m, plan_, d, n, s.ng, spd_);
  if (reflect && spawn_allowed(path, reflect_k)) {
    const Ray r = spawn_ray(s, reflect_dir(d, n));
    const Path child{path.depth + 1, path.weight * reflect_k};
    color += reflect_k * trace(r, QueryType::reflection, child, counters);
  }
  if (refract && spawn_allowed(path, m.kt)) {
    const Ray r = spawn_ray(s, refracted);
    color += m.kt * trace(r, QueryType::refraction, Path{path.depth + 1, path.weight * m.kt},
                          counters);
  }
  return color;
}

SpecularChildren specular_children(const Material& m, const EffectsPlan& plan, Vec3 d, Vec3 n,
                                   Vec3 ng, bool reflect_transmissive) {
  SpecularChildren c;
  c.reflect_k = m.ks;
  c.reflect = plan.reflection && (m.ks > 0.0f || (reflect_transmissive && m.kt > 0.0f));
  if (plan.refraction && m.kt > 0.0f) {
    const bool entering = glm::dot(d, ng) < 0.0f;  // arriving from the front of ng
    const float ior = m.ior > 0.0f ? m.ior : 1.0f;
    c.refract = refract_dir(d, n, entering ? 1.0f / ior : ior, c.refracted);
    if (!c.refract) {
      c.reflect_k = m.ks + m.kt;
      c.reflect = plan.reflection;
    }
  }
  return c;
}

}  // namespace cb
