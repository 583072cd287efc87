// Z-buffer eye-ray parity with brute force (issue 5): every eye ray of a camera grid, pixel
// centres and SPD corners, on the shared SPD scenes and on random scenes — also with the camera
// inside the scene, so primitives cross the hither plane and lie behind the camera. The buffer
// must also settle most rays itself: a strategy that always fell back would be exact and useless.
#include <gtest/gtest.h>

#include <filesystem>

#include "eye_parity.hpp"
#include "io/scene_io.hpp"
#include "parity.hpp"
#include "test_support.hpp"

namespace cb::test {
namespace {

const char* kCoverages[] = {"exact", "conservative"};

// Parity on the centre grid (n × n) and the SPD corner grid ((n+1) × (n+1)); returns the share
// of eye rays the buffer resolved without the secondary.
double expect_eye_parity(const Scene& s, int n, const std::string& what) {
  double resolved = 0;
  int runs = 0;
  for (const char* coverage : kCoverages)
    for (int grid : {n, n + 1}) {
      const CameraFrame frame(s.camera, grid, grid);
      const EyeParityReport r = check_eye_parity(s, frame, "zbuffer", {{"coverage", coverage}});
      EXPECT_EQ(r.mismatches, 0u) << what << " " << coverage << " " << grid << "x" << grid << ": "
                                  << r.first_failure;
      EXPECT_EQ(r.rays, uint64_t(grid) * uint64_t(grid));
      resolved += double(r.rays - r.fallbacks) / double(r.rays);
      ++runs;
    }
  return resolved / runs;
}

TEST(ZBufferParity, RandomScenes) {
  for (uint32_t seed : {3u, 4u, 5u}) {
    const Scene s = random_scene(seed, 250);
    EXPECT_GT(expect_eye_parity(s, 40, "random " + std::to_string(seed)), 0.5);
  }
}

TEST(ZBufferParity, CameraInsideTheScene) {
  // The eye among the primitives, a large hither: primitives cross the near plane, some lie
  // entirely behind the camera, some enclose it.
  for (uint32_t seed : {6u, 7u}) {
    Scene s = random_scene(seed, 250);
    // 1e-6: too near for the clip to be proven, primitives around the eye cover the whole grid.
    for (const float hither : {1e-6f, 1e-3f, 0.2f, 0.6f}) {
      s.camera.from = {0.1f, -0.05f, 0.2f};
      s.camera.at = {0.9f, 0.3f, -0.4f};
      s.camera.up = {0.0f, 1.0f, 0.0f};
      s.camera.fov_deg = 70.0f;
      s.camera.hither = hither;
      expect_eye_parity(s, 32, "inside " + std::to_string(seed) + " hither " +
                                   std::to_string(hither));
    }
  }
}

TEST(ZBufferParity, SharedSpdScenes) {
  CB_REQUIRE_SPD(dir);
  // The SPD standard sizes at 32×32 (33×33 corners), every other scene up to 10k primitives at
  // 12×12: brute force is the reference, so the grids stay small.
  const std::string standard[] = {"balls-s4", "gears-s4", "mount-s6", "rings-s7", "teapot-s12",
                                  "tetra-s6"};
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    if (entry.path().extension() != ".nff") continue;
    const std::string stem = entry.path().stem().string();
    const bool is_standard = std::find(std::begin(standard), std::end(standard), stem) !=
                             std::end(standard);
    const Scene s = load_scene(entry.path());
    if (!is_standard && s.primitive_count() > 10000) continue;
    const double resolved = expect_eye_parity(s, is_standard ? 32 : 12, stem);
    if (is_standard) {
      EXPECT_GT(resolved, 0.6) << stem;
    }
  }
}

}  // namespace
}  // namespace cb::test
