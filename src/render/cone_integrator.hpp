// Cone tracing (Amanatides, "Ray tracing with cones", SIGGRAPH 1984): one cone per pixel
// (render/pixel_cone.hpp) answered by the strategy's cone query, its fragments composited front
// to back by the coverage-fraction rule until the cone is covered. Each fragment is shaded at
// the point where the cone's ray nearest its axis meets it with the Whitted model's local terms
// (ambient, point lights with shadow rays), and spawns a reflection and a refraction cone that
// start with the parent's radius there and spread as the surface's curvature says (spheres;
// planes keep the spread), composited the same way. docs/cone-tracing.md says where this is
// approximate. Area lights cast soft shadows by one shadow cone each; point lights by rays.
#pragma once

#include <vector>

#include "render/camera_sample.hpp"
#include "render/integrator_base.hpp"
#include "render/whitted.hpp"
#include "scene/primitive_set.hpp"

namespace cb {

class ConeIntegrator : public IntegratorBase {
 public:
  // The rays searched for a fragment's shading point, nearest the axis first (a sunflower
  // pattern over the cross-section); a fragment none of them meets is too small to shade and
  // is left out (its coverage then shows the fragments behind it).
  static constexpr int kShadingRays = 64;
  // Compositing stops once less than this share of the cone is uncovered.
  static constexpr double kCovered = 1e-3;

  // Throws UsageError for a strategy without a cone walk.
  ConeIntegrator(const Scene& scene, const SurfaceGeometry& surfaces, const Strategy& strategy,
                 const EffectsPlan& plan, const RenderSettings& settings);

  EyeSample trace_eye(const CameraFrame& frame, const PixelSample& ps,
                      QueryCounters& counters) const;

 private:
  // Adaptive depth control's least weight for a child cone, whatever the cutoff: a fragment
  // covering a small share of its cone would otherwise spawn children as a whole ray does, and
  // every cone meets many fragments (a mirror ball among mirror balls: thousands per pixel).
  // A child below 1/256 changes an 8-bit pixel by less than a level on its own.
  static constexpr float kMinChildWeight = 1.0f / 256.0f;
  // A child cone spreads at most this much (tan of its half angle): beyond 45 degrees a cone
  // stands for no coherent bundle, and it meets most of the scene.
  static constexpr double kMaxChildSpread = 1.0;

  // The colour a cone sees: its fragments composited, the background behind; primitive `skip`
  // (a child's parent that it cannot see) is left out. `eye`, when given, gets the first shaded
  // fragment (the depth and primitive images).
  Vec3 trace(const ConeQuery& cone, int depth, float weight, QueryCounters& counters,
             EyeSample* eye, uint32_t skip = kNoPrim) const;
  // One fragment's colour: local terms at the shading point `ray` meets it (`hit`), and the
  // reflection and refraction cones there.
  Vec3 shade(const ConeQuery& cone, const Ray& ray, const Hit& hit, int depth, float weight,
             QueryCounters& counters) const;
  // An area light's unshadowed term is summed over a grid of this many points squared on it.
  static constexpr int kLightGrid = 4;

  // Area light `light` at shading point `s` by one shadow cone: its unshadowed term (the light
  // summed over a grid of points, no rays) times the share of the cone toward its centre, of
  // its solid angle, that occluders leave uncovered (the coverage-fraction rule, kt through
  // transmissive blockers). `self` is the shaded primitive, left out when it cannot occlude.
  Vec3 area_light(const AreaLight& light, const SurfacePoint& s, const Material& m, Vec3 v,
                  uint32_t self, QueryCounters& counters) const;
  bool spawn_allowed(int depth, float weight) const;

  float cutoff_;
  PrimitiveSet prims_;  // the fragments' own primitive tests, for their shading points
  // Per primitive, how fast its shading normal turns per unit length (1/R on a ball; on a patch
  // the largest turn of its vertex normals along an edge over the edge's length; 0 elsewhere):
  // what spreads the cones a fragment spawns.
  std::vector<float> curvature_;
};

}  // namespace cb
