// Turning an experiment's scene entry at one size into a Scene: load the file or run the
// generator, then apply the entry's transforms. Errors name the scene entry.
#pragma once

#include "harness/cells.hpp"
#include "harness/experiment.hpp"
#include "scene/scene.hpp"

namespace cb {

// InputError / UsageError from the loader or generator, prefixed with the instance's name.
Scene load_scene_instance(const Experiment& e, const SceneInstance& instance);

// Scales the polygon of largest area (the ground plane of most SPD scenes) by `factor` about
// its vertex centroid. InputError when the scene has no polygon.
void scale_largest_polygon(Scene& scene, double factor);

}  // namespace cb
