#include "render/cone_integrator.hpp"

#include <vector>

#include "render/pixel_cone.hpp"

namespace cb {

namespace {

// The first of the cone's shading rays (nearest the axis first: the axis itself, then the
// sunflower pattern outwards) that meets primitive `id` on the query's range, with its hit;
// the tests are counted as the fragment's primitive tests.
template <class Stats>
bool shading_hit(const PrimitiveSet& prims, const ConeQuery& q, uint32_t id, Ray& ray, Hit& hit,
                 Stats& stats) {
  for (int i = -1; i < ConeIntegrator::kShadingRays; ++i) {
    const ConeRay r = cone_ray(q.cone, i < 0 ? glm::dvec2(0.0) : nff_cone_sample(i, ConeIntegrator::kShadingRays));
    // dir's axial part is 1, so the ray's parameter is the axial distance the range bounds.
    ray = Ray{Vec3(r.org), float(q.tmin), Vec3(r.dir), float(q.tmax)};
    if (!is_valid(ray)) continue;
    hit = Hit{};
    hit.t = ray.tmax;
    if (prims.intersect(id, PreparedRay(ray), hit, stats)) return true;
  }
  return false;
}

}  // namespace

ConeIntegrator::ConeIntegrator(const Scene& scene, const SurfaceGeometry& surfaces,
                               const Strategy& strategy, const EffectsPlan& plan,
                               const RenderSettings& settings)
    : scene_(scene),
      tracer_{strategy, settings.count},
      whitted_(scene, surfaces, strategy, plan, settings),
      prims_(scene) {
  // A strategy without a cone walk refuses here, in one line, before any tile starts.
  std::vector<ConeFragment> probe;
  ConeQuery q;
  q.tmax = 0.0;
  strategy.cone(q, probe);
}

EyeSample ConeIntegrator::trace_eye(const CameraFrame& frame, const PixelSample& ps,
                                    QueryCounters& counters) const {
  const ConeQuery q = pixel_cone(frame, ps.x, ps.y);
  thread_local std::vector<ConeFragment> fragments;
  Counters& cone = counters.start(QueryType::cone);
  tracer_.cone(q, fragments, cone);
  EyeSample out;
  double uncovered = 1.0;
  Vec3 color(0.0f);
  for (const ConeFragment& f : fragments) {
    if (uncovered < kCovered) break;
    if (!(f.fraction > 0.0)) continue;
    Ray ray;
    Hit hit;
    const bool found = tracer_.count ? [&] {
      CountStats s{&cone};
      return shading_hit(prims_, q, f.prim, ray, hit, s);
    }() : [&] {
      NoStats s;
      return shading_hit(prims_, q, f.prim, ray, hit, s);
    }();
    if (!found) continue;
    if (out.prim == kNoPrim) out.t = float(f.depth), out.prim = f.prim;
    // The coverage-fraction rule: this fragment covers its fraction of what is still uncovered.
    const double weight = uncovered * f.fraction;
    color += float(weight) * whitted_.shade_hit(ray, hit, float(weight), counters);
    uncovered *= 1.0 - f.fraction;
  }
  out.color = color + float(uncovered) * scene_.background;
  return out;
}

}  // namespace cb
