// Cone tracing (Amanatides, "Ray tracing with cones", SIGGRAPH 1984): one cone per pixel
// (render/pixel_cone.hpp) answered by the strategy's cone query, its fragments composited front
// to back by the coverage-fraction rule until the cone is covered, each fragment shaded as the
// Whitted tracer shades a hit (local illumination, shadow rays to point lights, reflection and
// refraction as rays) at the point where the cone's ray nearest its axis meets it.
// docs/cone-tracing.md says where this is approximate.
#pragma once

#include <memory>

#include "render/camera_sample.hpp"
#include "render/whitted.hpp"
#include "scene/primitive_set.hpp"

namespace cb {

class ConeIntegrator {
 public:
  // The rays searched for a fragment's shading point, nearest the axis first (a sunflower
  // pattern over the cross-section); a fragment none of them meets is too small to shade and
  // is left out (its coverage then shows the fragments behind it).
  static constexpr int kShadingRays = 64;
  // Compositing stops once less than this share of the cone is uncovered.
  static constexpr double kCovered = 1e-3;

  ConeIntegrator(const Scene& scene, const SurfaceGeometry& surfaces, const Strategy& strategy,
                 const EffectsPlan& plan, const RenderSettings& settings);

  EyeSample trace_eye(const CameraFrame& frame, const PixelSample& ps,
                      QueryCounters& counters) const;

 private:
  const Scene& scene_;
  Tracer tracer_;
  WhittedIntegrator whitted_;
  PrimitiveSet prims_;  // the fragments' own primitive tests, for their shading points
};

}  // namespace cb
