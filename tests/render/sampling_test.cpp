// Tests of the sample placement: strata grids, the storage-free permutation, the disk and
// hemisphere warps, and the Phong-lobe weights (unbiased under both samplings).
#include "render/sampling.hpp"

#include <gtest/gtest.h>

#include <set>

#include "core/rng.hpp"

namespace cb {
namespace {

TEST(Sampling, StrataGridFactorsEveryCount) {
  for (uint32_t n : {1u, 2u, 4u, 8u, 12u, 16u, 32u, 1024u, 7u}) {
    const StrataGrid g(n);
    EXPECT_EQ(g.cols * g.rows, n);
    EXPECT_LE(g.cols, g.rows);
  }
  EXPECT_EQ(StrataGrid(32).cols, 4u);
  EXPECT_EQ(StrataGrid(7).cols, 1u);
}

TEST(Sampling, StratifiedPointsLieInTheirStratum) {
  const uint32_t n = 8;  // 2 × 4
  for (uint32_t i = 0; i < n; ++i) {
    const Vec2 lo = stratified(i, n, Vec2(0.0f)), hi = stratified(i, n, Vec2(0.999f));
    EXPECT_FLOAT_EQ(lo.x, float(i % 2) / 2.0f);
    EXPECT_FLOAT_EQ(lo.y, float(i / 2) / 4.0f);
    EXPECT_LT(hi.x, float(i % 2 + 1) / 2.0f);
    EXPECT_LT(hi.y, float(i / 2 + 1) / 4.0f);
  }
  EXPECT_LT(stratified(0, 1, Vec2(0x1.fffffep-1f)).x, 1.0f);
}

TEST(Sampling, PermuteIndexIsAPermutationAndDependsOnTheSeed) {
  for (uint32_t n : {1u, 2u, 3u, 17u, 64u, 1000u}) {
    for (uint32_t seed : {0u, 1u, 12345u}) {
      std::set<uint32_t> seen;
      for (uint32_t i = 0; i < n; ++i) {
        const uint32_t p = permute_index(i, n, seed);
        ASSERT_LT(p, n);
        seen.insert(p);
      }
      EXPECT_EQ(seen.size(), n);
    }
  }
  int differ = 0;
  for (uint32_t i = 0; i < 64; ++i) differ += permute_index(i, 64, 1) != permute_index(i, 64, 2);
  EXPECT_GT(differ, 32);
}

TEST(Sampling, ConcentricDiskStaysInsideAndCoversTheRim) {
  float max_r = 0.0f;
  for (int i = 0; i <= 20; ++i)
    for (int j = 0; j <= 20; ++j) {
      const float r = glm::length(concentric_disk(Vec2(float(i) / 20.0f, float(j) / 20.0f)));
      EXPECT_LE(r, 1.0f + 1e-6f);
      max_r = std::max(max_r, r);
    }
  EXPECT_NEAR(max_r, 1.0f, 1e-6f);
  EXPECT_EQ(concentric_disk(Vec2(0.5f)), Vec2(0.0f));
}

TEST(Sampling, LobeSamplesFollowTheLobeDensity) {
  // Mean cosine to the axis under density (e+1)/(2π)cos^e is (e+1)/(e+2).
  const Vec3 axis = glm::normalize(Vec3(0.3f, 1.0f, -0.2f));
  for (float e : {1.0f, 10.0f, 100.0f}) {
    double sum = 0.0;
    const int n = 20000;
    Rng rng(RngKey{1, 2, 3, uint32_t(e)});
    for (int i = 0; i < n; ++i) {
      const Vec3 w = sample_phong_lobe(axis, e, Vec2(rng.uniform(), rng.uniform()));
      ASSERT_NEAR(glm::length(w), 1.0f, 1e-5f);
      sum += glm::dot(w, axis);
    }
    EXPECT_NEAR(sum / n, (e + 1.0) / (e + 2.0), 0.01) << e;
  }
}

TEST(Sampling, ImportanceAndUniformLobeWeightsEstimateTheSameIntegral) {
  // ∫ over the upper hemisphere of the lobe: 1 when the axis is the normal, less when tilted.
  const Vec3 n(0, 0, 1);
  const Vec3 tilted = glm::normalize(Vec3(1.0f, 0.0f, 0.3f));
  const float e = 20.0f;
  double imp = 0.0, uni = 0.0;
  const int count = 200000;
  Rng rng(RngKey{9, 9, 9, 9});
  for (int i = 0; i < count; ++i) {
    const Vec2 u(rng.uniform(), rng.uniform());
    imp += sample_lobe(tilted, n, e, false, u).weight;
    uni += sample_lobe(tilted, n, e, true, u).weight;
  }
  EXPECT_NEAR(imp / count, uni / count, 0.02);
  EXPECT_LT(imp / count, 1.0);
  Rng rng2(RngKey{1, 1, 1, 1});
  double straight = 0.0;
  for (int i = 0; i < 20000; ++i)
    straight += sample_lobe(n, n, e, true, Vec2(rng2.uniform(), rng2.uniform())).weight;
  EXPECT_NEAR(straight / 20000, 1.0, 0.05);
  EXPECT_NEAR(phong_lobe_pdf(1.0f, e), (e + 1.0f) / (2.0f * kPi), 1e-6f);
  EXPECT_EQ(phong_lobe_pdf(-0.1f, e), 0.0f);
}

}  // namespace
}  // namespace cb
