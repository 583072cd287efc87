// A view-independent source of diffuse light: what a diffuse surface point sends toward any
// viewer. The radiosity solution is one; the Whitted integrator, given one, shades with it in
// place of its ambient and diffuse terms (the view-dependent second pass of radiosity).
#pragma once

#include "core/ray.hpp"
#include "render/surface.hpp"

namespace cb {

class DiffuseRadiance {
 public:
  virtual ~DiffuseRadiance() = default;
  // The diffusely reflected and emitted radiance leaving `s`, the surface of `hit`.
  virtual Vec3 radiance(const SurfacePoint& s, const Hit& hit) const = 0;
};

}  // namespace cb
