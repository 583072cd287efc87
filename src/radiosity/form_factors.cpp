#include "radiosity/form_factors.hpp"

#include <oneapi/tbb/enumerable_thread_specific.h>
#include <oneapi/tbb/parallel_for.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <memory>

#include "core/error.hpp"
#include "core/progress.hpp"
#include "core/rng.hpp"
#include "render/sampling.hpp"
#include "render/spawn.hpp"

namespace cb {
namespace {

enum : uint32_t { kPurposePair = 40, kPurposeLight = 41, kPurposeFrom = 42 };

// A patch point as the surface a shadow ray leaves from: its own normal on every count.
SurfacePoint surface_point(const PatchPoint& q) {
  SurfacePoint s;
  s.p = q.p, s.err = q.err, s.ng = s.nf = s.ns = q.n;
  return s;
}

}  // namespace

void check_form_factor_options(const FormFactorOptions& o) {
  if (o.rays == 0 || o.rays > kMaxRays)
    throw UsageError("--rays: must be in 1.." + std::to_string(kMaxRays));
  if (o.hemicube == 1 || o.hemicube % 2 != 0 || o.hemicube > 4096)
    throw UsageError("--hemicube: the resolution must be even, 2..4096 (0: ray casting)");
}

PatchCoupling::PatchCoupling(const Mesh& mesh, const ShadowContext& shadows,
                             const FormFactorOptions& o)
    : mesh_(mesh), shadows_(shadows), options_(o) {}

double point_to_polygon(DVec3 x, DVec3 n, std::span<const DVec3> polygon) {
  std::array<DVec3, 16> clipped;
  std::size_t m = 0;
  for (std::size_t e = 0; e < polygon.size() && m + 2 <= clipped.size(); ++e) {
    const DVec3 p = polygon[e], q = polygon[(e + 1) % polygon.size()];
    const double dp = glm::dot(n, p - x), dq = glm::dot(n, q - x);
    if (dp > 0.0) clipped[m++] = p;
    if ((dp > 0.0) != (dq > 0.0)) clipped[m++] = p + (q - p) * (dp / (dp - dq));
  }
  if (m < 3) return 0.0;
  double sum = 0.0;
  for (std::size_t e = 0; e < m; ++e) {
    const DVec3 v0 = clipped[e] - x, v1 = clipped[(e + 1) % m] - x;
    const DVec3 c = glm::cross(v0, v1);
    const double len = glm::length(c);
    if (!(len > 0.0)) continue;
    sum += std::atan2(len, glm::dot(v0, v1)) * glm::dot(n, c) / len;
  }
  return std::fabs(sum) / (2.0 * double(kPi));
}

namespace {

// A planar patch's corners, or an empty span for a curved one.
std::span<const DVec3> corners(const Patch& p, std::array<DVec3, 4>& out) {
  switch (p.shape) {
    case PatchShape::triangle:
      out = {DVec3(p.a), DVec3(p.b), DVec3(p.c), DVec3(0.0)};
      return {out.data(), 3};
    case PatchShape::parallelogram:
      out = {DVec3(p.a), DVec3(p.a) + DVec3(p.b), DVec3(p.a) + DVec3(p.b) + DVec3(p.c),
             DVec3(p.a) + DVec3(p.c)};
      return {out.data(), 4};
    default:
      return {};
  }
}

}  // namespace

double pair_samples(const Mesh& mesh, uint32_t i, uint32_t j, uint32_t k,
                    std::vector<PairSample>& out) {
  out.clear();
  if (i == j) return 0.0;  // planar and convex patches do not see themselves
  // The points are sampled on one patch; a planar other patch is then integrated exactly from
  // each point, leaving only visibility to the rays. Two curved patches fall back to pairs.
  uint32_t from_index = std::min(i, j), to_index = std::max(i, j);
  std::array<DVec3, 4> storage;
  std::span<const DVec3> exact = corners(mesh.patches[to_index], storage);
  if (exact.empty()) {
    exact = corners(mesh.patches[from_index], storage);
    if (!exact.empty()) std::swap(from_index, to_index);
  }
  const Patch& from = mesh.patches[from_index];
  const Patch& to = mesh.patches[to_index];
  const double disc = 0.5 * (double(from.area) + double(to.area)) / k;
  // The points a patch is sampled at are its own, the same toward every other patch: toward
  // planar patches the factors of one point then add up to at most 1, as the patches it sees
  // share its hemisphere, so a row cannot outgrow what its patch emits however few the rays.
  // The points aimed at are the pair's own.
  Rng rng_from(RngKey{from_index, 0, 0, kPurposeFrom});
  Rng rng(RngKey{std::min(i, j), std::max(i, j), 0, kPurposePair});
  const uint32_t shuffle = uint32_t(rng.bits());
  for (uint32_t s = 0; s < k; ++s) {
    const Vec2 jx(rng_from.uniform(), rng_from.uniform()), jy(rng.uniform(), rng.uniform());
    const PatchPoint x = from.at(stratified(s, k, jx));
    const PatchPoint y = to.at(shuffled_stratum(s, k, shuffle, jy));
    double weight;
    if (!exact.empty()) {
      if (!(glm::dot(DVec3(to.normal), DVec3(x.p) - exact[0]) > 0.0)) continue;  // behind it
      weight = point_to_polygon(DVec3(x.p), DVec3(x.n), exact);
    } else {
      const DVec3 w = DVec3(y.p) - DVec3(x.p);
      const double r2 = glm::dot(w, w);
      const double cos_x = glm::dot(DVec3(x.n), w), cos_y = -glm::dot(DVec3(y.n), w);
      if (!(cos_x > 0.0) || !(cos_y > 0.0) || !(r2 > 0.0)) continue;
      weight = double(to.area) * (cos_x * cos_y / r2) / (kPi * r2 + disc);
    }
    if (!(weight > 0.0)) continue;
    const Vec3 w = y.p - x.p;
    // The target leaves its own surface toward x, so that the ray stops short of it.
    out.push_back({x, offset_ray_origin(y.p, y.err, y.n, -w), weight,
                   glm::dot(x.n, w) > 0.0f && glm::dot(y.n, w) < 0.0f});
  }
  return double(from.area);
}

Ray pair_ray(const PairSample& s) { return spawn_ray_to(surface_point(s.from), s.target); }

double PatchCoupling::coupling(uint32_t i, uint32_t j, QueryCounters& counters) const {
  thread_local std::vector<PairSample> samples;
  const double area = pair_samples(mesh_, i, j, options_.rays, samples);
  double sum = 0.0;
  for (const PairSample& s : samples) {
    const float visible = s.ray ? shadow_transmittance(shadows_, surface_point(s.from), s.target,
                                                       QueryType::formfactor, counters)
                                : 1.0f;
    sum += visible * s.weight;
  }
  return area * sum / options_.rays;
}

Vec3 PatchCoupling::point_light_term(uint32_t i, std::span<const PointLight> lights, bool shadows,
                                     QueryCounters& counters) const {
  const Patch& patch = mesh_.patches[i];
  const uint32_t k = options_.rays;
  Rng rng(RngKey{i, 0, 0, kPurposeLight});
  Vec3 sum(0.0f);
  for (uint32_t s = 0; s < k; ++s) {
    const Vec2 jitter(rng.uniform(), rng.uniform());
    const PatchPoint x = patch.at(stratified(s, k, jitter));
    for (const PointLight& light : lights) {
      Vec3 l = light.position - x.p;
      const float dist = glm::length(l);
      if (!(dist > 0.0f)) continue;
      const float cos_x = glm::dot(x.n, l / dist);
      if (!(cos_x > 0.0f)) continue;
      const float visible =
          shadows ? shadow_transmittance(shadows_, surface_point(x), light.position,
                                         QueryType::shadow, counters)
                  : 1.0f;
      sum += visible * light.f_att(dist) * cos_x * light.color;
    }
  }
  return sum / float(k);
}

std::vector<float> form_factor_matrix(const PatchCoupling& coupling, std::size_t n,
                                      QueryCounters& counters, bool progress) {
  std::vector<float> f(n * n, 0.0f);
  tbb::enumerable_thread_specific<QueryCounters> local;
  std::unique_ptr<Progress> bar;
  if (progress) bar = std::make_unique<Progress>("form factors", uint64_t(n));
  tbb::parallel_for(std::size_t(0), n, [&](std::size_t i) {
    QueryCounters& c = local.local();
    for (std::size_t j = i + 1; j < n; ++j) {
      const double g = coupling.coupling(uint32_t(i), uint32_t(j), c);
      if (g == 0.0) continue;
      f[i * n + j] = float(g / coupling.area(uint32_t(i)));
      f[j * n + i] = float(g / coupling.area(uint32_t(j)));
    }
    if (bar) bar->advance(1);
  });
  if (bar) bar->finish();
  for (const QueryCounters& c : local) counters += c;
  return f;
}

}  // namespace cb
