// How much of a cone's cross-section a primitive covers: cone tracing's geometry (Amanatides,
// "Ray tracing with cones", SIGGRAPH 1984). A cone stands for the bundle of rays through its
// cross-section; a primitive's coverage is the fraction of those rays that meet it. Polygons
// are exact (by central projection), spheres follow Amanatides' disc rule (an approximation),
// NFF cones are sampled with a fixed pattern of rays. docs/cone-tracing.md derives each and
// gives the measured errors. Everything is in double.
#pragma once

#include <glm/glm.hpp>

#include <limits>
#include <span>

#include "core/math.hpp"
#include "scene/ray_cone.hpp"

namespace cb {

// The points at axial distance t >= 0 from the apex whose distance from the axis (unit) is at
// most radius_at(t). tan_half_angle = 0 is a cylinder (a ray with a radius), start_radius = 0
// a pointed cone, both 0 a ray. Both are >= 0.
struct ConeSpec {
  DVec3 apex{0.0};
  DVec3 axis{0.0, 0.0, 1.0};
  double tan_half_angle = 0.0;
  double start_radius = 0.0;

  double radius_at(double t) const { return start_radius + t * tan_half_angle; }
};

// The cone's ray through the point q of its cross-section in relative units (|q| <= 1, in the
// basis cone_basis gives): it starts on the cross-section at t = 0 and keeps its relative place
// in every cross-section, so its direction has axial component 1 and its parameter is the axial
// distance. Uniform q over the unit disc is a uniform choice of the cone's rays.
struct ConeRay {
  DVec3 org, dir;
};
ConeRay cone_ray(const ConeSpec& cone, glm::dvec2 q);

// The unit vectors u, v that complete the axis to a right-handed orthonormal basis (u, v, axis):
// the cross-section's coordinates.
void cone_basis(const DVec3& axis, DVec3& u, DVec3& v);

// A coverage and the primitive's depth along the cone: the axial distance from the apex of its
// nearest covered point (+inf when the coverage is 0), the key a cone query sorts by.
struct ConeCoverage {
  double fraction = 0.0;
  double depth = std::numeric_limits<double>::infinity();
};

// A planar polygon (a triangle, an NFF polygon; vertices in order, either orientation, convex
// or not): the exact fraction of the cone's rays that pass through it at t >= 0, and the depth
// of its nearest point inside the cone. Parts nearer to a pointed cone's apex than
// kConeNearPlane times the polygon's extent about the apex are left out (the division of the
// central projection needs a positive distance). A ray (both spreads 0) gives 1 when it hits
// the polygon, else 0. With an axial range [t_min, t_max], only the polygon's part at axial
// distances in it counts (the rays that meet the polygon on the range).
inline constexpr double kConeNearPlane = 1e-9;
ConeCoverage polygon_coverage_and_depth(const ConeSpec& cone, std::span<const DVec3> vertices,
                                        double t_min = 0.0,
                                        double t_max = std::numeric_limits<double>::infinity());
inline double polygon_coverage(const ConeSpec& cone, std::span<const DVec3> vertices) {
  return polygon_coverage_and_depth(cone, vertices).fraction;
}

// A sphere as a solid ball, by Amanatides' rule: its silhouette seen from the cone's virtual
// apex taken as the disc of radius tan(alpha) at tan(beta) from the axis in the plane at unit
// distance (alpha = asin(radius / distance), beta the centre's angle off the axis), overlapped
// with the cone's disc of radius tan(half angle). A ball containing the virtual apex covers
// everything; one wholly behind the start (t < 0), or whose centre is not in front of the
// virtual apex, nothing. A cylinder projects along the axis: the ball's cross-section disc
// against the start disc, which is exact. A ray gives 1 when it meets the ball at t >= 0.
double sphere_coverage(const ConeSpec& cone, const DVec3& centre, double radius);

// An NFF cone or cylinder (scene/ray_cone.hpp, its sidedness included): the fraction of a
// fixed pattern of kNffConeSamples of the cone's rays (nff_cone_sample, uniform over the
// cross-section) that the project's intersect_cone kernel hits, and the nearest hit's axial
// distance. The kernel is the renderer's, in float, so a sample ray hits exactly when the
// renderer's ray would.
inline constexpr int kNffConeSamples = 256;
ConeCoverage nff_cone_coverage_and_depth(const ConeSpec& cone, const ConeFrame& frame,
                                         int samples = kNffConeSamples);
inline double nff_cone_coverage(const ConeSpec& cone, const ConeFrame& frame,
                                int samples = kNffConeSamples) {
  return nff_cone_coverage_and_depth(cone, frame, samples).fraction;
}

// Sample i of n over the unit disc: Vogel's sunflower spiral (radius sqrt((i + 1/2) / n),
// golden-angle turns), equal area per sample and no clumps.
glm::dvec2 nff_cone_sample(int i, int n);

}  // namespace cb
