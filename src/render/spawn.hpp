// Secondary rays that leave a surface without hitting it again: the origin is pushed past the
// hit point's error bound along the geometric normal, to the side the new ray leaves on, and
// rounded away from the surface (pbrt-v4's OffsetRayOrigin idea). Rays then start at tmin = 0;
// there is no fixed epsilon anywhere.
#pragma once

#include "core/ray.hpp"
#include "render/surface.hpp"

namespace cb {

// `p` with error bound `err` on a surface with geometric normal `n`, moved to the side of the
// surface that direction `w` points to.
Vec3 offset_ray_origin(Vec3 p, Vec3 err, Vec3 n, Vec3 w);

// A ray leaving surface `s` in direction `dir` (any length; stored as given), on [0, inf].
Ray spawn_ray(const SurfacePoint& s, Vec3 dir);

// A ray leaving `s` toward `target` (a light): unit direction, tmax = the distance to it.
Ray spawn_ray_to(const SurfacePoint& s, Vec3 target);

}  // namespace cb
