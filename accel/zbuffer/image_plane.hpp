// The z-buffer's view of a camera: a CameraFrame's eye-ray sample grid in double precision
// (camera space, the image plane z = 1 and continuous sample coordinates), with the conservative
// sample rectangle of a box clipped to the near region. All error margins live here.
#pragma once

#include <glm/vec3.hpp>

#include "core/bounds.hpp"
#include "scene/camera.hpp"

namespace cb {

using DVec3 = glm::dvec3;

// Inclusive sample ranges; empty when x0 > x1 or y0 > y1.
struct SampleRect {
  int x0 = 0, y0 = 0, x1 = -1, y1 = -1;
  bool empty() const { return x0 > x1 || y0 > y1; }
};

// Error margins of the rasteriser, each far above what float32 rounding can produce (the proof
// of exactness in zbuffer.hpp rests on them): a kernel hit lies within kPositionRel·R of the
// exact primitive (R = distance from the eye to the primitive's far box corner), and a
// triangle's kernel t is within kDepthRel·R of its exact plane depth where the ray meets the
// plane at least kMinCosine from grazing. (A float32 kernel's hit is off by a few ulps of the
// coordinates, ~1e-7·R; 1e-5 is a hundredfold that. A smaller position margin lets more
// primitives near the eye be clipped instead of tested at every sample.)
inline constexpr double kPositionRel = 1e-5;
inline constexpr double kDepthRel = 1e-3;
inline constexpr double kMinCosine = 1e-2;

class ImagePlane {
 public:
  explicit ImagePlane(const CameraFrame& frame);

  const CameraFrame& frame() const { return frame_; }
  int nx() const { return frame_.nx; }
  int ny() const { return frame_.ny; }
  double hither() const { return frame_.hither; }

  // Camera space: x right, y up, z forward (depth), from the float frame vectors taken exactly.
  DVec3 to_camera(Vec3 p) const;
  // Image-plane point (X, Y) = (x / z, y / z) of a sample, and the inverse.
  double plane_x(double sx) const;
  double plane_y(double sy) const;
  double sample_x(double X) const;
  double sample_y(double Y) const;
  // Where a float eye ray's exact direction may project away from its sample's nominal point.
  double direction_slack() const { return direction_slack_; }

  // Depth below which no eye-ray hit can lie (half the hither distance).
  double near_clip() const { return 0.5 * frame_.hither; }
  // Samples whose eye ray can hit anything inside `box` (grown by the position margin); the
  // whole grid when the margin reaches the near clip. `full` reports the latter.
  SampleRect rect_of(const Box3& box, bool* full = nullptr) const;
  // Samples covering the image-plane rectangle [X0, X1] x [Y0, Y1] (X0 <= X1, Y0 <= Y1).
  SampleRect rect_of_plane(double X0, double X1, double Y0, double Y1) const;
  // A lower bound on the t of every eye-ray hit on geometry inside `box` (0 when none is known):
  // t >= the hit's depth, and the geometry is within the position margin of the box.
  double near_t(const Box3& box) const;
  SampleRect full_rect() const { return {0, 0, frame_.nx - 1, frame_.ny - 1}; }

 private:
  CameraFrame frame_;
  DVec3 origin_, right_, up_, forward_;
  double direction_slack_;
};

}  // namespace cb
