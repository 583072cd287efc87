// Parity with brute force: every strategy must return the same closest hit (primitive id and
// t, bit for bit) and the same occlusion answer as `brute` on every ray (DESIGN.md rule 3).
// Also the random scenes and rays the parity and stability suites share.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/ray.hpp"
#include "scene/cone_query.hpp"
#include "scene/scene.hpp"

namespace cb::test {

// A scene of `n` mixed primitives (spheres, triangles, convex and concave polygons, cones and
// cylinders, some two-sided or inside-visible, some overlapping) in roughly [-1, 1]^3.
Scene random_scene(uint32_t seed, uint32_t n);

// Rays against a scene's box: from outside, from inside, axis-parallel (with 0 and -0
// components), starting on the box boundary, and with finite tmax.
std::vector<Ray> random_rays(const Scene& scene, uint32_t seed, uint32_t n);

// Eye rays on a coarse grid through the scene's camera (pixel centres).
std::vector<Ray> camera_rays(const Scene& scene, int width, int height);

struct ParityReport {
  uint64_t rays = 0, hits = 0, closest_mismatch = 0, occluded_mismatch = 0, count_mismatch = 0;
  std::string first_failure;
};

// Compares `strategy` (with `params`) against brute force on `rays`, for both the counting and
// the timing variant (which must agree with each other, too), ray by ray and in one batch.
ParityReport check_parity(const Scene& scene, const std::vector<Ray>& rays,
                          const std::string& strategy, const nlohmann::json& params);

// Cone queries from inside and outside the scene's box, most aimed into it: spreads from a ray
// to 45°, some with a start radius, some on a bounded range.
std::vector<ConeQuery> random_cones(const Scene& scene, uint32_t seed, int n);

struct ConeParityReport {
  uint64_t cones = 0, fragments = 0, prim_tests = 0, mismatch = 0;
  std::string first_failure;
};

// Brute force's answer to each cone.
std::vector<std::vector<ConeFragment>> brute_cone_answers(const Scene& scene,
                                                          const std::vector<ConeQuery>& cones);

// Compares `strategy`'s cone answers with brute force's (`expected`: brute_cone_answers),
// fragment for fragment (bit for bit), for both variants; each fragment must be one hit_* of the
// counting variant, whose counts are the same run twice.
ConeParityReport check_cone_parity(const Scene& scene, const std::vector<ConeQuery>& cones,
                                   const std::vector<std::vector<ConeFragment>>& expected,
                                   const std::string& strategy, const nlohmann::json& params);

}  // namespace cb::test

// gtest assertion form: reports the first mismatching ray.
#define CB_EXPECT_PARITY(scene, rays, name, params)                                      \
  do {                                                                                   \
    const auto report_ = ::cb::test::check_parity(scene, rays, name, params);            \
    EXPECT_EQ(report_.closest_mismatch + report_.occluded_mismatch + report_.count_mismatch, \
              0u)                                                                        \
        << name << " " << nlohmann::json(params).dump() << ": " << report_.first_failure; \
  } while (0)
