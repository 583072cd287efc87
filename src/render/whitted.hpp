// The Whitted recursive ray tracer of the seed lecture: per colour channel
//   I = ka·Ia·C + Σ_i S_i·f_att,i·Ip,i·[kd·C·(N·L_i) + ks·(R_i·V)^n] + ks·Ir + kt·It
// with shadow rays (transmissive blockers attenuate by kt), mirror reflection, Snell
// refraction with total internal reflection, and adaptive depth control. It spawns only the
// ray types the EffectsPlan allows and counts every ray it traces by type.
#pragma once

#include <vector>

#include "accel/strategy.hpp"
#include "core/query_counters.hpp"
#include "render/diffuse_radiance.hpp"
#include "render/effects_plan.hpp"
#include "render/integrator_base.hpp"
#include "render/render_settings.hpp"
#include "render/surface.hpp"

namespace cb {

// What one eye ray produced: colour, and the first hit for the depth / primitive-id images.
struct EyeSample {
  Vec3 color{0.0f};
  float t = -1.0f;          // eye-ray hit distance; -1 = miss
  uint32_t prim = kNoPrim;
};

// Records the eye ray's first hit in `out` and counts it as `eye_hit`.
inline void record_eye_hit(EyeSample& out, const Hit& hit, QueryCounters& counters) {
  ++counters[QueryType::eye][Counter::eye_hit];
  out.t = hit.t;
  out.prim = hit.prim;
}

class WhittedIntegrator : public IntegratorBase {
 public:
  // Keeps references to all four; `settings.spd` selects the SPD standard procedure.
  WhittedIntegrator(const Scene& scene, const SurfaceGeometry& surfaces, const Strategy& strategy,
                    const EffectsPlan& plan, const RenderSettings& settings);

  // Traces one eye ray and its whole ray tree; rays and (when counting) tests go to `counters`,
  // each query's to the counters of its type.
  // `sample` is the ray's index in the grid announced by Strategy::prepare_eye_rays, or
  // kNoSample when none was: the eye ray then goes to the strategy as an ordinary ray.
  static constexpr uint32_t kNoSample = 0xffffffffu;
  EyeSample trace_eye(const Ray& ray, QueryCounters& counters, uint32_t sample = kNoSample) const;

  Vec3 ambient() const { return ambient_; }
  const std::vector<PointLight>& lights() const { return lights_; }

 private:
  struct Path {
    int depth;     // of the ray being traced; the eye ray is 1
    float weight;  // product of reflection / transmission coefficients down to this ray
  };

  Vec3 trace(const Ray& ray, QueryType kind, Path path, QueryCounters& counters) const;
  Vec3 shade(const Ray& ray, const Hit& hit, Path path, QueryCounters& counters) const;
  // Whether a child ray of coefficient `k` is worth tracing (max depth, adaptive cutoff).
  bool spawn_allowed(Path path, float k) const;

  bool spd_;
  float cutoff_;
  std::vector<PointLight> lights_;  // with the SPD intensities applied
  Vec3 ambient_;
  const DiffuseRadiance* diffuse_;  // the radiosity second pass, or nullptr
};

// Mirror direction of `d` about unit normal `n`.
inline Vec3 reflect_dir(Vec3 d, Vec3 n) { return d - 2.0f * glm::dot(d, n) * n; }

// Snell refraction of unit `d` through unit normal `n` (facing the incoming ray, dot(d, n) <= 0)
// with relative index eta = n_from / n_to; false on total internal reflection.
bool refract_dir(Vec3 d, Vec3 n, float eta, Vec3& out);

// The specular children of a hit, shared by the Whitted and distributed tracers: a mirror ray
// of weight ks when the plan allows reflection and ks > 0 (or always on transmissive surfaces
// when `reflect_transmissive`, SPD's rule), a refraction ray of weight kt when the plan allows
// refraction, entering or leaving by the side of `ng`; total internal reflection folds the
// transmitted part into the mirror ray (weight ks + kt, one ray).
struct SpecularChildren {
  bool reflect = false, refract = false;
  float reflect_k = 0.0f;
  Vec3 refracted{0.0f};
};
SpecularChildren specular_children(const Material& m, const EffectsPlan& plan, Vec3 d, Vec3 n,
                                   Vec3 ng, bool reflect_transmissive);

}  // namespace cb
