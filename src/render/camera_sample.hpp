// Eye rays of the Monte Carlo integrators: stratified jittered positions in the pixel (the
// centre when there is one sample, so one sample reproduces Whitted's ray) and a thin lens.
#pragma once

#include "core/ray.hpp"
#include "scene/camera.hpp"

namespace cb {

struct PixelSample {
  int x = 0, y = 0;
  uint32_t pixel = 0;  // y · width + x: the key of every random number of the pixel
  uint32_t index = 0;  // which of the pixel's samples
  uint32_t count = 1;  // samples per pixel
};

// Eye ray for one sample; with `lens` the ray starts on a disk of the camera's aperture and
// passes through the point where the pinhole ray meets the focal plane.
Ray camera_ray(const CameraFrame& frame, const Camera& camera, bool lens, const PixelSample& ps);

}  // namespace cb
