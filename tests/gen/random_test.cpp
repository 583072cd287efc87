// SplitMix64 and its conversions: the reference output sequence (so seeds mean the same on every
// platform), ranges, and the rough shape of the distributions the generators rely on.
#include "gen/random.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace cb::gen {
namespace {

TEST(SplitMix64, ReproducesTheReferenceSequence) {
  // The published SplitMix64 outputs for seed 0.
  SplitMix64 g(0);
  EXPECT_EQ(g.next(), 0xe220a8397b1dcdafull);
  EXPECT_EQ(g.next(), 0x6e789e6aa1b965f4ull);
  EXPECT_EQ(g.next(), 0x06c45d188009454full);
}

TEST(SplitMix64, UniformAndBelowStayInRange) {
  SplitMix64 g(7);
  int counts[5] = {};
  for (int i = 0; i < 100000; ++i) {
    const double u = g.uniform();
    ASSERT_GE(u, 0.0);
    ASSERT_LT(u, 1.0);
    const uint32_t b = g.below(5);
    ASSERT_LT(b, 5u);
    ++counts[b];
  }
  for (int c : counts) EXPECT_NEAR(c, 20000, 800);
}

TEST(SplitMix64, GaussianHasUnitVariance) {
  SplitMix64 g(3);
  double sum = 0, sum2 = 0;
  const int n = 100000;
  for (int i = 0; i < n; ++i) {
    const double x = g.gaussian();
    ASSERT_LE(std::fabs(x), 6.0);
    sum += x;
    sum2 += x * x;
  }
  EXPECT_NEAR(sum / n, 0.0, 0.02);
  EXPECT_NEAR(sum2 / n, 1.0, 0.03);
}

TEST(HashUniform, IsAFunctionOfItsKeysOnly) {
  EXPECT_EQ(hash_uniform(1, 2, 3), hash_uniform(1, 2, 3));
  EXPECT_NE(hash_uniform(1, 2, 3), hash_uniform(1, 2, 4));
  EXPECT_NE(hash_uniform(1, 2, 3), hash_uniform(2, 2, 3));
  EXPECT_NE(hash_uniform(0, 0, 1), hash_uniform(0, 1, 0));
}

}  // namespace
}  // namespace cb::gen
