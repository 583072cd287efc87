// Tests of direct illumination: area-light samples average to the analytic cosine-weighted
// solid angle (over π) for disks and spheres, faces, and the stratified light samples.
#include "render/direct_light.hpp"

#include <gtest/gtest.h>

#include "render/sampling.hpp"

namespace cb {
namespace {

// Mean of intensity·(N·L) over stratified samples at the origin, normal +z.
double mean_irradiance(const AreaLight& light, uint32_t n) {
  double sum = 0.0;
  Rng rng(RngKey{1, 0, 0, 0});
  for (uint32_t i = 0; i < n; ++i) {
    const Vec2 u = stratified(i, n, Vec2(rng.uniform(), rng.uniform()));
    const LightSample s = sample_area_light(light, Vec3(0.0f), u);
    const float cos_n = glm::normalize(s.point).z;
    if (cos_n > 0.0f) sum += double(s.intensity.x) * cos_n;
  }
  return sum / n;
}

TEST(AreaLight, DiskOnAxisGivesItsFormFactor) {
  AreaLight disk;
  disk.shape = AreaShape::disk;
  disk.position = {0, 0, 2};
  disk.normal = {0, 0, -1};
  disk.radius = 1.0f;
  disk.color = Vec3(3.0f);
  // ∫cos dω / π = R² / (R² + h²).
  EXPECT_NEAR(mean_irradiance(disk, 4096), 3.0 * 1.0 / 5.0, 3e-3);
  disk.normal = {0, 0, 1};  // facing away: no light, and no sample claims any
  EXPECT_EQ(mean_irradiance(disk, 64), 0.0);
}

TEST(AreaLight, SphereGivesItsFormFactor) {
  AreaLight sphere;
  sphere.shape = AreaShape::sphere;
  sphere.position = {0, 0, 3};
  sphere.radius = 1.0f;
  sphere.color = Vec3(2.0f);
  // A sphere on the normal: ∫cos dω / π = (R / D)².
  EXPECT_NEAR(mean_irradiance(sphere, 4096), 2.0 / 9.0, 2e-3);
  // Sample points lie on the sphere.
  const LightSample s = sample_area_light(sphere, Vec3(0.0f), Vec2(0.2f, 0.7f));
  EXPECT_NEAR(glm::length(s.point - sphere.position), 1.0f, 1e-5f);
}

TEST(AreaLight, RectangleMatchesADiskOfTheSameSmallArea) {
  // Far away, a light's shape does not matter: only area, distance and orientation do.
  AreaLight rect;
  rect.position = {-0.1f, -0.1f, 10.0f};
  rect.u = {0, 0.2f, 0};  // u × v = −z: facing the origin
  rect.v = {0.2f, 0, 0};
  AreaLight disk;
  disk.shape = AreaShape::disk;
  disk.position = {0, 0, 10};
  disk.normal = {0, 0, -1};
  disk.radius = 0.2f / std::sqrt(kPi);
  EXPECT_NEAR(mean_irradiance(rect, 256) / mean_irradiance(disk, 256), 1.0, 1e-3);
  // Rectangles emit toward u × v only.
  std::swap(rect.u, rect.v);
  EXPECT_EQ(mean_irradiance(rect, 16), 0.0);
}

TEST(AreaLight, PixelStrataCoverTheLightOnce) {
  // Across the 4 samples of a pixel × 4 light samples, the 16 strata are all used once.
  const RngKey key{5, 0, 1, 0};
  std::set<std::pair<int, int>> cells;
  for (uint32_t sample = 0; sample < 4; ++sample) {
    Rng rng(RngKey{5, sample, 1, 16});
    for (uint32_t k = 0; k < 4; ++k) {
      const Vec2 u = light_sample_point(LightStrata{4, 4, sample}, k, 0, key, rng);
      cells.emplace(int(u.x * 4.0f), int(u.y * 4.0f));
    }
  }
  EXPECT_EQ(cells.size(), 16u);
}

}  // namespace
}  // namespace cb
