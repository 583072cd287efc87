#include "render/cone_integrator.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include "render/direct_light.hpp"
#include "render/pixel_cone.hpp"
#include "render/spawn.hpp"

namespace cb {

namespace {

// The first of the cone's shading rays (nearest the axis first: the axis itself, then the
// sunflower pattern outwards) that meets primitive `id` on the query's range, with its hit;
// the tests are counted as the cone's primitive tests.
template <class Stats>
bool shading_hit(const PrimitiveSet& prims, const ConeQuery& q, uint32_t id, Ray& ray, Hit& hit,
                 Stats& stats) {
  for (int i = -1; i < ConeIntegrator::kShadingRays; ++i) {
    const glm::dvec2 at = i < 0 ? glm::dvec2(0.0) : nff_cone_sample(i, ConeIntegrator::kShadingRays);
    const ConeRay r = cone_ray(q.cone, at);
    // dir's axial part is 1, so the ray's parameter is the axial distance the range bounds.
    ray = Ray{Vec3(r.org), float(q.tmin), Vec3(r.dir), float(q.tmax)};
    if (!is_valid(ray)) continue;
    hit = Hit{};
    hit.t = ray.tmax;
    if (prims.intersect(id, PreparedRay(ray), hit, stats)) return true;
  }
  return false;
}

float curvature_of(const Scene& scene, uint32_t id) {
  const PrimRef ref = scene.prims[id];
  if (ref.type == PrimType::sphere) return 1.0f / scene.spheres[ref.index].radius;
  if (ref.type != PrimType::triangle) return 0.0f;
  const Triangle& t = scene.triangles[ref.index];
  if (!t.has_normals) return 0.0f;
  float most = 0.0f;
  for (int i = 0; i < 3; ++i) {
    const int j = (i + 1) % 3;
    const float edge = glm::length(t.v[j] - t.v[i]);
    if (edge > 0.0f)
      most = std::max(most, glm::length(glm::normalize(t.n[j]) - glm::normalize(t.n[i])) / edge);
  }
  return std::isfinite(most) ? most : 0.0f;
}

// A child cone from a surface point: apex at the spawned ray's origin, along its direction,
// starting with the parent's radius there.
ConeQuery child_cone(const SurfacePoint& s, Vec3 dir, double radius, double tan_half_angle) {
  const Ray r = spawn_ray(s, dir);
  ConeQuery q;
  q.cone.apex = DVec3(r.org);
  q.cone.axis = glm::normalize(DVec3(r.dir));
  q.cone.start_radius = radius;
  q.cone.tan_half_angle = tan_half_angle;
  return q;
}

}  // namespace

ConeIntegrator::ConeIntegrator(const Scene& scene, const SurfaceGeometry& surfaces,
                               const Strategy& strategy, const EffectsPlan& plan,
                               const RenderSettings& settings)
    : IntegratorBase(scene, surfaces, strategy, plan, settings),
      cutoff_(std::max(settings.cutoff, kMinChildWeight)),
      prims_(scene) {
  curvature_.resize(scene.primitive_count());
  for (uint32_t id = 0; id < curvature_.size(); ++id) curvature_[id] = curvature_of(scene, id);
  // A strategy without a cone walk refuses here, in one line, before any tile starts.
  std::vector<ConeFragment> probe;
  ConeQuery q;
  q.tmax = 0.0;
  strategy.cone(q, probe);
}

bool ConeIntegrator::spawn_allowed(int depth, float weight) const {
  return depth < max_depth_ && !(weight < cutoff_);
}

EyeSample ConeIntegrator::trace_eye(const CameraFrame& frame, const PixelSample& ps,
                                    QueryCounters& counters) const {
  EyeSample out;
  out.color = trace(pixel_cone(frame, ps.x, ps.y), 1, 1.0f, counters, &out);
  return out;
}

Vec3 ConeIntegrator::trace(const ConeQuery& q, int depth, float weight, QueryCounters& counters,
                           EyeSample* eye, uint32_t skip) const {
  std::vector<ConeFragment> fragments;
  Counters& cone = counters.start(QueryType::cone);
  tracer_.cone(q, fragments, cone);
  double uncovered = 1.0;
  Vec3 color(0.0f);
  for (const ConeFragment& f : fragments) {
    if (uncovered < kCovered) break;
    if (!(f.fraction > 0.0) || f.prim == skip) continue;
    Ray ray;
    Hit hit;
    bool found;
    if (tracer_.count) {
      CountStats s{&cone};
      found = shading_hit(prims_, q, f.prim, ray, hit, s);
    } else {
      NoStats s;
      found = shading_hit(prims_, q, f.prim, ray, hit, s);
    }
    if (!found) continue;
    if (eye && eye->prim == kNoPrim) eye->t = float(f.depth), eye->prim = f.prim;
    // The coverage-fraction rule: this fragment covers its fraction of what is still uncovered.
    const double share = uncovered * f.fraction;
    color += float(share) * shade(q, ray, hit, depth, weight * float(share), counters);
    uncovered *= 1.0 - f.fraction;
  }
  return color + float(uncovered) * scene_.background;
}

Vec3 ConeIntegrator::area_light(const AreaLight& light, const SurfacePoint& s, const Material& m,
                                 Vec3 v, uint32_t self, QueryCounters& counters) const {
  const float le = std::max({light.color.x, light.color.y, light.color.z});
  if (!(le > 0.0f)) return Vec3(0.0f);
  // The unshadowed light: the light's own term at kLightGrid^2 points of a grid over it (no
  // rays), each standing for its share of the light; their intensities Le·Ω/π give Ω.
  Vec3 lit(0.0f);
  double solid_angle = 0.0;
  const ShadowContext unshadowed{scene_, surfaces_, tracer_, false};
  constexpr int n = kLightGrid;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      const LightSample ls = sample_area_light(light, s.p, Vec2((i + 0.5f) / n, (j + 0.5f) / n));
      if (ls.intensity == Vec3(0.0f)) continue;
      const PointLight share{ls.point, ls.intensity / float(n * n), Vec3(0.0f)};
      add_point_lights(unshadowed, std::span(&share, 1), false, s, m, v, lit, counters);
      solid_angle += double(kPi) * double(std::max({ls.intensity.x, ls.intensity.y, ls.intensity.z})) /
                     double(le) / double(n * n);
    }
  if (lit == Vec3(0.0f)) return lit;
  // The shadow cone: toward the light's centre, of the light's solid angle (a cone of half
  // angle alpha spans about pi tan^2(alpha)).
  const Ray toward = spawn_ray_to(s, sample_area_light(light, s.p, Vec2(0.5f)).point);
  ConeQuery q;
  q.cone.apex = DVec3(toward.org);
  q.cone.axis = DVec3(toward.dir);
  q.cone.tan_half_angle = std::min(kMaxChildSpread, std::sqrt(solid_angle / double(kPi)));
  q.tmax = double(toward.tmax);
  std::vector<ConeFragment> fragments;
  tracer_.cone(q, fragments, counters.start(QueryType::cone));
  double visible = 1.0;
  for (const ConeFragment& f : fragments) {
    if (f.prim == self) continue;
    const float kt = plan_.transmissive_shadows ? scene_.materials[scene_.material_of(f.prim)].kt : 0.0f;
    visible *= 1.0 - f.fraction * (1.0 - double(kt));
  }
  return float(visible) * lit;
}

Vec3 ConeIntegrator::shade(const ConeQuery& q, const Ray& ray, const Hit& hit, int depth,
                           float weight, QueryCounters& counters) const {
  const auto [s, m, d] = shading(ray, hit);
  Vec3 color = m.ka * scene_.ambient * m.color;
  const ShadowContext shadows{scene_, surfaces_, tracer_, plan_.transmissive_shadows};
  add_point_lights(shadows, scene_.lights, plan_.shadow, s, m, -d, color, counters);
  const PrimType type = prims_.type(hit.prim);
  const bool planar = type == PrimType::triangle || type == PrimType::polygon;
  if (plan_.area_light)
    for (const AreaLight& light : scene_.area_lights)
      color += area_light(light, s, m, -d, planar || type == PrimType::sphere ? hit.prim : kNoPrim,
                          counters);
  if (!m.raytrace) return color;

  // The cone's radius at the shading point, and the curvature that spreads what it spawns: the
  // normal turns by r times it across a footprint of radius r (r / R on a ball).
  const double axial = glm::dot(DVec3(s.p) - q.cone.apex, q.cone.axis);
  const double radius = q.cone.radius_at(std::max(0.0, axial));
  const double curvature = curvature_[hit.prim];
  const double tan = q.cone.tan_half_angle;
  // A child starts on its parent's surface, whose start disc the parent cuts: a plane, and a
  // ball that the child leaves, cannot meet it again, so the child leaves it out; a refraction
  // cone into a ball sees the ball's far side, and a cylinder's inside may see itself.

  const auto [reflect, refract, reflect_k, refracted] =
      specular_children(m, plan_, d, s.ns, s.ng, false);
  if (reflect && spawn_allowed(depth, weight * reflect_k)) {
    // A mirror keeps the spread and adds twice the normal's turn across the footprint.
    const ConeQuery child = child_cone(s, reflect_dir(d, s.ns), radius,
                                       std::min(kMaxChildSpread, tan + 2.0 * radius * curvature));
    const uint32_t skip = planar || type == PrimType::sphere ? hit.prim : kNoPrim;
    color += reflect_k * trace(child, depth + 1, weight * reflect_k, counters, nullptr, skip);
  }
  if (refract && spawn_allowed(depth, weight * m.kt)) {
    // Snell's law to first order: angles across the interface scale by eta cos_i / cos_t, and
    // the curved surface adds (1 - eta) times the normal's turn.
    const bool entering = glm::dot(d, s.ng) < 0.0f;
    const double ior = m.ior > 0.0f ? m.ior : 1.0;
    const double eta = entering ? 1.0 / ior : ior;
    const double cos_i = std::clamp(-double(glm::dot(d, s.ns)), 0.0, 1.0);
    const double cos_t = std::max(1e-3, std::fabs(double(glm::dot(refracted, s.ns))));
    const double spread = eta * tan * cos_i / cos_t + std::fabs(1.0 - eta) * radius * curvature;
    const ConeQuery child = child_cone(s, refracted, radius, std::min(kMaxChildSpread, spread));
    const bool leaves_ball = type == PrimType::sphere && !entering;
    color += m.kt * trace(child, depth + 1, weight * m.kt, counters, nullptr,
                          planar || leaves_ball ? hit.prim : kNoPrim);
  }
  return color;
}

}  // namespace cb
