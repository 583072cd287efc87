// Tests of the counter-based generator: reproducible per key, independent of call order across
// keys, in [0, 1), and roughly uniform.
#include "core/rng.hpp"

#include <gtest/gtest.h>

#include <set>

namespace cb {
namespace {

TEST(Rng, SameKeySameStreamWhateverElseWasDrawn) {
  Rng a(RngKey{7, 3, 2, 1});
  std::vector<float> first;
  for (int i = 0; i < 8; ++i) first.push_back(a.uniform());
  Rng other(RngKey{8, 3, 2, 1});
  for (int i = 0; i < 100; ++i) other.uniform();  // no shared state
  Rng b(RngKey{7, 3, 2, 1});
  for (int i = 0; i < 8; ++i) EXPECT_EQ(b.uniform(), first[std::size_t(i)]);
}

TEST(Rng, EveryKeyFieldChangesTheStream) {
  const float base = Rng(RngKey{1, 2, 3, 4}).uniform();
  EXPECT_NE(Rng(RngKey{2, 2, 3, 4}).uniform(), base);
  EXPECT_NE(Rng(RngKey{1, 3, 3, 4}).uniform(), base);
  EXPECT_NE(Rng(RngKey{1, 2, 4, 4}).uniform(), base);
  EXPECT_NE(Rng(RngKey{1, 2, 3, 5}).uniform(), base);
  // Swapped fields are different keys too.
  EXPECT_NE(Rng(RngKey{2, 1, 3, 4}).uniform(), base);
  EXPECT_NE(Rng(RngKey{1, 2, 4, 3}).uniform(), base);
}

TEST(Rng, UniformInUnitIntervalWithMeanAndBinsNearExpected) {
  int bins[10] = {};
  double sum = 0.0;
  const int n = 100000;
  for (uint32_t p = 0; p < 1000; ++p) {
    Rng rng(RngKey{p, 0, 0, 0});
    for (int i = 0; i < n / 1000; ++i) {
      const float u = rng.uniform();
      ASSERT_GE(u, 0.0f);
      ASSERT_LT(u, 1.0f);
      sum += u;
      ++bins[int(u * 10.0f)];
    }
  }
  EXPECT_NEAR(sum / n, 0.5, 0.005);                // σ of the mean ≈ 0.0009
  for (int b : bins) EXPECT_NEAR(b, n / 10, 400);  // σ ≈ 95
}

}  // namespace
}  // namespace cb
