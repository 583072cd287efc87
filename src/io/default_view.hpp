// A camera and a light for scene files that carry none (OBJ always, NFF without a `v` block):
// the whole scene in view from the +z side with y up (the OBJ convention), one light near the eye.
#pragma once

#include "core/bounds.hpp"
#include "scene/camera.hpp"
#include "scene/light.hpp"

namespace cb {

Camera camera_for_bounds(const Box3& bounds);
PointLight light_for_view(const Camera& camera, const Box3& bounds);

}  // namespace cb
