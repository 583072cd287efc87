// The workloads' rays, generated once per scene and shared by every strategy so that all see
// exactly the same rays: eye rays through pixel centres; shadow rays from the eye-ray hits to
// each point light; diffuse rays, cosine-distributed about the normal at each eye-ray hit from
// a counter-based generator keyed by pixel and sample; reflection rays, the eye ray's mirror
// image at each eye-ray hit; cones, one per pixel from the eye (render/pixel_cone.hpp).
// Secondary rays leave the surface with
// the renderer's error-bound offset (render/spawn.hpp). The hits they start from, and every
// workload's reference answers, come from one reference strategy (all strategies agree).
// Whitted and SPD workloads are full renders; their reference is the reference's ray counts.
#pragma once

#include <vector>

#include "harness/experiment.hpp"
#include "harness/trace.hpp"
#include "scene/primitive_set.hpp"

namespace cb {

// One RaySet per workload, in the same order; `scene` must outlive them (render workloads
// point to it).
std::vector<RaySet> make_ray_sets(const std::vector<WorkloadSpec>& workloads, const Scene& scene,
                                  const Strategy& reference);

// A cosine-distributed unit direction about unit normal n from the stateless stream
// (seed, pixel, sample): identical on every machine (IEEE-exact arithmetic and sqrt only).
Vec3 cosine_direction(Vec3 n, uint64_t seed, uint64_t pixel, uint64_t sample);

}  // namespace cb
