#include "radiosity/solver.hpp"

#include <oneapi/tbb/enumerable_thread_specific.h>
#include <oneapi/tbb/parallel_for.h>

#include <algorithm>
#include <chrono>
#include <functional>
#include <cmath>
#include <memory>

#include "core/error.hpp"
#include "core/progress.hpp"
#include "radiosity/hemicube.hpp"
#include "render/effects_plan.hpp"
#include "render/surface.hpp"

namespace cb {
namespace {

using Clock = std::chrono::steady_clock;
double ms_since(Clock::time_point t) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t).count();
}

float brightness(Vec3 c) { return c.x + c.y + c.z; }

// E_i: emission plus what the point lights give each patch directly, in parallel.
std::vector<Vec3> emitted(const Scene& scene, const Mesh& mesh, const PatchCoupling& coupling,
                          bool shadows, QueryCounters& counters) {
  const std::size_t n = mesh.patches.size();
  std::vector<Vec3> e(n);
  tbb::enumerable_thread_specific<QueryCounters> local;
  tbb::parallel_for(std::size_t(0), n, [&](std::size_t i) {
    const Patch& p = mesh.patches[i];
    e[i] = p.emission;
    if (!scene.lights.empty() && brightness(p.reflectance) > 0.0f)
      e[i] += p.reflectance *
              coupling.point_light_term(uint32_t(i), scene.lights, shadows, local.local());
  });
  for (const QueryCounters& c : local) counters += c;
  return e;
}

// Form factors estimated with too few rays can sum past 1 in a row; where ρ times that passes 1
// the iteration can grow without bound: it stops and says so rather than save a wrong picture
// (Gauss–Seidel once a reflecting patch passes 1e3 times the brightest emitted radiance,
// progressive once the unshot power passes 1e3 times the emitted).
[[noreturn]] void throw_diverged(double brightest) {
  throw UsageError("radiosity: the solution diverges (a reflecting patch reached " +
                   std::to_string(brightest) +
                   "): a patch's form factors times its reflectance sum past 1 (too few --rays, "
                   "or surfaces that absorb nothing)");
}

void gauss_seidel(const std::vector<float>& f, const std::vector<Vec3>& e, const Mesh& mesh,
                  const SolveOptions& o, RadiosityResult& r) {
  const std::size_t n = e.size();
  // Far past anything the emitters can light (Le / (1 - ρ) with ρ up to 0.999).
  float bound = 0.0f;
  for (const Vec3& v : e) bound = std::max(bound, 1e3f * max_component(v));
  r.radiance = e;
  std::vector<Vec3>& l = r.radiance;
  const auto gathered = [&](std::size_t i) {
    Vec3 sum(0.0f);
    const float* row = f.data() + i * n;
    for (std::size_t j = 0; j < n; ++j) sum += row[j] * l[j];
    return e[i] + mesh.patches[i].reflectance * sum;
  };
  for (r.iterations = 1; r.iterations <= o.max_iterations; ++r.iterations) {
    // Measured on the patches that reflect: light patches, far brighter, would hide them.
    float change = 0.0f, brightest = 0.0f;
    for (std::size_t i = 0; i < n; ++i) {
      const Vec3 next = gathered(i);
      if (brightness(mesh.patches[i].reflectance) > 0.0f) {
        change = std::max(change, max_component(glm::abs(next - l[i])));
        brightest = std::max(brightest, max_component(next));
      }
      l[i] = next;
    }
    if (!(change > o.tolerance * brightest)) {
      r.converged = true;
      break;
    }
    if (!(brightest <= bound)) throw_diverged(brightest);
  }
  r.iterations = std::min<uint64_t>(r.iterations, o.max_iterations);
  float worst = 0.0f, brightest = 0.0f;
  for (std::size_t i = 0; i < n; ++i) {
    if (!(brightness(mesh.patches[i].reflectance) > 0.0f)) continue;
    worst = std::max(worst, max_component(glm::abs(gathered(i) - l[i])));
    brightest = std::max(brightest, max_component(l[i]));
  }
  r.residual = brightest > 0.0f ? double(worst) / brightest : 0.0;
}

// A shooter's couplings G_ij to every patch j that reflects (others may be left at 0).
using ShootingRow = std::function<void(uint32_t shooter, std::vector<double>& g)>;

void progressive(const ShootingRow& shooting_row, const std::vector<Vec3>& e, const Mesh& mesh,
                 const SolveOptions& o, RadiosityResult& r) {
  const std::size_t n = e.size();
  r.radiance = e;
  std::vector<Vec3> unshot = e;
  const auto power = [&](std::size_t i) { return double(brightness(unshot[i])) * mesh.patches[i].area; };
  double emitted_power = 0.0, area = 0.0, reflected = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    emitted_power += power(i);
    area += mesh.patches[i].area;
    reflected += double(mesh.patches[i].reflectance.x + mesh.patches[i].reflectance.y +
                        mesh.patches[i].reflectance.z) / 3.0 * mesh.patches[i].area;
  }
  const uint64_t max_shots = o.max_shots > 0 ? o.max_shots : 50 * uint64_t(n);
  std::unique_ptr<Progress> bar;
  if (o.progress) bar = std::make_unique<Progress>("shots", max_shots);
  std::vector<double> g(n);
  double remaining = emitted_power;
  for (r.iterations = 0; r.iterations < max_shots; ++r.iterations) {
    remaining = 0.0;
    std::size_t shooter = 0;
    for (std::size_t i = 0; i < n; ++i) {
      remaining += power(i);
      if (power(i) > power(shooter)) shooter = i;
    }
    if (!(remaining > o.tolerance * emitted_power)) break;
    if (!(remaining <= 1e3 * emitted_power)) throw_diverged(remaining / area);
    const Vec3 shot = unshot[shooter];
    unshot[shooter] = Vec3(0.0f);
    shooting_row(uint32_t(shooter), g);
    for (std::size_t j = 0; j < n; ++j) {
      const Patch& p = mesh.patches[j];
      if (j == shooter || g[j] == 0.0 || !(brightness(p.reflectance) > 0.0f)) continue;
      const Vec3 gained = p.reflectance * float(g[j] / p.area) * shot;
      r.radiance[j] += gained;
      unshot[j] += gained;
    }
    if (bar) bar->advance(1);
  }
  if (bar) bar->finish();
  remaining = 0.0;
  Vec3 unshot_sum(0.0f);
  for (std::size_t i = 0; i < n; ++i) {
    remaining += power(i);
    unshot_sum += unshot[i] * mesh.patches[i].area;
  }
  r.residual = emitted_power > 0.0 ? remaining / emitted_power : 0.0;
  r.converged = !(remaining > o.tolerance * emitted_power);
  if (o.ambient && area > 0.0) {
    const double mean_reflectance = reflected / area;
    r.ambient = unshot_sum / float(area * std::max(1e-6, 1.0 - mean_reflectance));
    for (std::size_t i = 0; i < n; ++i) r.radiance[i] += mesh.patches[i].reflectance * r.ambient;
  }
}

// The full matrix from hemicubes: row i is patch i's hemicube; the columns of area-light
// patches, which no hemicube sees, come from the lights' own rows by reciprocity.
std::vector<float> hemicube_matrix(const Hemicube& hemicube, const Mesh& mesh,
                                   QueryCounters& counters, bool progress) {
  const std::size_t n = mesh.patches.size();
  std::vector<float> f(n * n, 0.0f);
  std::vector<float> row(n);
  std::unique_ptr<Progress> bar;
  if (progress) bar = std::make_unique<Progress>("hemicubes", uint64_t(n));
  for (std::size_t i = 0; i < n; ++i) {
    std::fill(row.begin(), row.end(), 0.0f);
    hemicube.add_row(uint32_t(i), row, counters);
    std::copy(row.begin(), row.end(), f.begin() + i * n);
    if (bar) bar->advance(1);
  }
  if (bar) bar->finish();
  for (std::size_t l = mesh.light_patches_begin; l < n; ++l)
    for (std::size_t i = 0; i < mesh.light_patches_begin; ++i)
      f[i * n + l] = mesh.patches[l].area * f[l * n + i] / mesh.patches[i].area;
  return f;
}

}  // namespace

const char* solver_name(SolverKind k) {
  switch (k) {
    case SolverKind::automatic: return "auto";
    case SolverKind::gauss_seidel: return "gauss-seidel";
    case SolverKind::progressive: return "progressive";
  }
  return "?";
}

SolverKind solver_from_name(const std::string& name) {
  for (const SolverKind k : {SolverKind::automatic, SolverKind::gauss_seidel, SolverKind::progressive})
    if (name == solver_name(k)) return k;
  throw UsageError("--solver: unknown solver '" + name + "' (auto, gauss-seidel, progressive)");
}

void check_solve_options(const SolveOptions& o) {
  if (!(o.tolerance > 0.0) || !(o.tolerance < 1.0))
    throw UsageError("--tolerance: must be in (0, 1)");
  if (o.max_iterations == 0) throw UsageError("--max-iterations: must be at least 1");
  if (o.max_matrix_mb == 0) throw UsageError("--max-matrix-mb: must be at least 1");
}

RadiosityResult solve_radiosity(const Scene& scene, const Mesh& mesh, const Strategy& strategy,
                                const FormFactorOptions& ff, const SolveOptions& o) {
  check_solve_options(o);
  check_form_factor_options(ff);
  bool emits = !scene.lights.empty(), reflects = false;
  for (const Patch& p : mesh.patches) {
    emits = emits || brightness(p.emission) > 0.0f;
    reflects = reflects || brightness(p.reflectance) > 0.0f;
  }
  if (!emits)
    throw InputError("radiosity: the scene has no emitter (no point light, area light or "
                     "material with emission)");
  if (!reflects) throw InputError("radiosity: the scene has no diffuse surface (kd·C is 0 everywhere)");

  const std::size_t n = mesh.patches.size();
  const double matrix_mb = double(n) * double(n) * sizeof(float) / (1024.0 * 1024.0);
  SolverKind kind = o.kind;
  if (kind == SolverKind::automatic)
    kind = matrix_mb <= double(o.max_matrix_mb) && n <= 8192 ? SolverKind::gauss_seidel
                                                               : SolverKind::progressive;
  if (kind == SolverKind::gauss_seidel && matrix_mb > double(o.max_matrix_mb))
    throw UsageError("--solver gauss-seidel: the full matrix of " + std::to_string(n) +
                     " patches needs " + std::to_string(uint64_t(std::ceil(matrix_mb))) +
                     " MB, past --max-matrix-mb " + std::to_string(o.max_matrix_mb) +
                     "; use --solver progressive");

  RadiosityResult r;
  r.solver = kind;
  const EffectsPlan plan = plan_effects(scene, false);
  const SurfaceGeometry surfaces(scene);
  const ShadowContext shadows{scene, surfaces, Tracer{strategy, o.count}, plan.transmissive_shadows};
  const PatchCoupling coupling(mesh, shadows, ff);

  auto start = Clock::now();
  const std::vector<Vec3> e = emitted(scene, mesh, coupling, plan.shadow, r.counters);
  const Hemicube hemicube(scene, mesh, surfaces, strategy, ff.hemicube, o.count);
  if (kind == SolverKind::gauss_seidel) {
    const std::vector<float> f = ff.hemicube > 0
                                     ? hemicube_matrix(hemicube, mesh, r.counters, o.progress)
                                     : form_factor_matrix(coupling, n, r.counters, o.progress);
    r.form_factor_ms = ms_since(start);
    start = Clock::now();
    gauss_seidel(f, e, mesh, o, r);
    r.solve_ms = ms_since(start);
  } else {
    r.form_factor_ms = ms_since(start);
    start = Clock::now();
    tbb::enumerable_thread_specific<QueryCounters> local;
    std::vector<float> row(n);
    const ShootingRow shooting_row = [&](uint32_t shooter, std::vector<double>& g) {
      if (ff.hemicube > 0) {
        std::fill(row.begin(), row.end(), 0.0f);
        hemicube.add_row(shooter, row, r.counters);
        for (std::size_t j = 0; j < n; ++j) g[j] = double(mesh.patches[shooter].area) * row[j];
        return;
      }
      tbb::parallel_for(std::size_t(0), n, [&](std::size_t j) {
        g[j] = brightness(mesh.patches[j].reflectance) > 0.0f
                   ? coupling.coupling(shooter, uint32_t(j), local.local())
                   : 0.0;
      });
    };
    progressive(shooting_row, e, mesh, o, r);
    for (const QueryCounters& c : local) r.counters += c;
    r.solve_ms = ms_since(start);  // the couplings of each shot included
  }
  return r;
}

}  // namespace cb
