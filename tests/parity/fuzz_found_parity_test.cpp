// Inputs the fuzzers found disagreeing with brute force, kept as regression cases: each scene
// file (tests/data/fuzz) with the ray the fuzzer reported, and the fuzzers' own rays.
#include <gtest/gtest.h>

#include "io/scene_io.hpp"
#include "parity.hpp"
#include "test_support.hpp"

namespace cb::test {
namespace {

// Triangles with one vertex ~10^5 and ~3x10^8 units up from the rest: a ray starting 2x10^7
// up hits the taller sliver at t ~ 1.3; bvh builder=median missed it (found by fuzz_nff).
TEST(FuzzFound, HugeZSliverIsHitByEveryBvh) {
  const Scene scene = load_scene(source_path("tests/data/fuzz/nff-huge-z-sliver.nff"));
  Ray ray;
  ray.org = Vec3(0.736737072f, 0.146865189f, 22356804.0f);
  ray.dir = Vec3(-0.148510754f, -0.426691681f, -0.892120302f);
  ray.tmin = 0.0f;
  ray.tmax = kInf;
  std::vector<Ray> rays = {ray};
  for (const Ray& r : camera_rays(scene, 4, 3)) rays.push_back(r);
  for (const nlohmann::json& params :
       {nlohmann::json{{"builder", "median"}}, nlohmann::json{{"builder", "median"}, {"width", 8}},
        nlohmann::json{{"builder", "sah-binned"}}, nlohmann::json{{"builder", "sbvh"}, {"width", 8}}})
    CB_EXPECT_PARITY(scene, rays, "bvh", params);
}

}  // namespace
}  // namespace cb::test
