// One cone per pixel (cone tracing's eye cone, Amanatides 1984): from the eye along the pixel
// centre's eye ray, from the hither plane on, of the pixel's solid angle times spread^2. The
// cone integrator traces it, and so does the harness's `cone` workload.
#pragma once

#include "scene/camera.hpp"
#include "scene/cone_query.hpp"

namespace cb {

// At angle theta off the view axis a pixel of side d on the image plane at unit distance spans
// the solid angle d^2 cos^3(theta): the half angle is spread d cos^1.5(theta) / sqrt(pi). The
// frame's grid must be the pixel centres (nx = width). Throws UsageError when the half angle
// reaches 90 degrees.
ConeQuery pixel_cone(const CameraFrame& frame, int x, int y, double spread = 1.0);

}  // namespace cb
