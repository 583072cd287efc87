// PreparedRay chooses its shear axes by table lookups and divides in SIMD (for incoherent
// rays' sake); every constant must stay what the plain per-component formulas give, bit for
// bit, since the watertight triangle kernel and the slab test are exact only with them.
#include "core/prepared_ray.hpp"

#include <gtest/gtest.h>

#include <bit>
#include <random>
#include <utility>

namespace cb {
namespace {

// The formulas PreparedRay replaced: branches and scalar divisions.
struct ReferenceConstants {
  Vec3 inv_dir;
  int sign[3];
  int kx, ky, kz;
  float sx, sy, sz;
  explicit ReferenceConstants(const Vec3& dir) {
    for (int i = 0; i < 3; ++i) {
      inv_dir[i] = 1.0f / dir[i];
      sign[i] = std::signbit(dir[i]) ? 1 : 0;
    }
    kz = max_dimension(glm::abs(dir));
    kx = kz + 1 == 3 ? 0 : kz + 1;
    ky = kx + 1 == 3 ? 0 : kx + 1;
    if (dir[kz] < 0.0f) std::swap(kx, ky);
    sx = dir[kx] / dir[kz];
    sy = dir[ky] / dir[kz];
    sz = 1.0f / dir[kz];
  }
};

uint32_t bits(float x) { return std::bit_cast<uint32_t>(x); }

void expect_same_constants(const Vec3& dir) {
  Ray ray;
  ray.dir = dir;
  const PreparedRay r(ray);
  const ReferenceConstants ref(dir);
  const std::string what = "dir " + std::to_string(dir.x) + " " + std::to_string(dir.y) + " " +
                           std::to_string(dir.z);
  for (int i = 0; i < 3; ++i) {
    ASSERT_EQ(bits(r.inv_dir[i]), bits(ref.inv_dir[i])) << what << " axis " << i;
    ASSERT_EQ(r.sign[i], ref.sign[i]) << what << " axis " << i;
  }
  ASSERT_EQ(r.kz, ref.kz) << what;
  ASSERT_EQ(r.kx, ref.kx) << what;
  ASSERT_EQ(r.ky, ref.ky) << what;
  ASSERT_EQ(bits(r.sx), bits(ref.sx)) << what;
  ASSERT_EQ(bits(r.sy), bits(ref.sy)) << what;
  ASSERT_EQ(bits(r.sz), bits(ref.sz)) << what;
}

TEST(PreparedRay, ConstantsMatchThePlainFormulasBitForBit) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> u(-1.0f, 1.0f);
  const float specials[] = {0.0f, -0.0f, 1.0f, -1.0f, 0.5f, -0.5f, 1e-30f, -1e-30f, 3e38f};
  for (int iter = 0; iter < 200000; ++iter) {
    Vec3 d(u(rng), u(rng), u(rng));
    // Ties of |components| (max_dimension's order decides), zeros of either sign (infinite
    // reciprocals), tiny and huge components (overflowing shears).
    for (int a = 0; a < 3; ++a)
      if (rng() % 4 == 0) d[a] = specials[rng() % std::size(specials)];
    if (rng() % 5 == 0) d[rng() % 3] = (rng() % 2 ? 1.0f : -1.0f) * std::fabs(d[rng() % 3]);
    if (d == Vec3(0.0f)) continue;  // not a valid ray
    expect_same_constants(d);
  }
  // Every sign pattern of every axis-aligned and every all-equal direction.
  for (int s = 0; s < 8; ++s) {
    const Vec3 sg(s & 1 ? -1.0f : 1.0f, s & 2 ? -1.0f : 1.0f, s & 4 ? -1.0f : 1.0f);
    expect_same_constants(sg);
    for (int a = 0; a < 3; ++a) {
      Vec3 d(0.0f);
      d[a] = sg[a];
      expect_same_constants(d);
    }
  }
}

}  // namespace
}  // namespace cb
