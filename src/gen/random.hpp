// The generators' random numbers: SplitMix64 (Steele, Lea & Flood 2014) with conversions that use
// only integer and IEEE-exact float arithmetic, so a seed gives the same scene on every standard
// library and CPU (std:: distributions and libm transcendental functions give no such promise).
#pragma once

#include <cstdint>

namespace cb::gen {

class SplitMix64 {
 public:
  explicit SplitMix64(uint64_t seed) : state_(seed) {}

  uint64_t next() {
    uint64_t z = (state_ += 0x9e3779b97f4a7c15ull);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
    return z ^ (z >> 31);
  }

  // Uniform in [0, 1) with 53 random bits.
  double uniform() { return double(next() >> 11) * 0x1.0p-53; }
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }

  // Uniform integer in [0, n), n > 0 (Lemire's multiply-shift; its bias of n / 2^32 is far
  // below anything a generated scene could show).
  uint32_t below(uint32_t n) { return uint32_t(((next() >> 32) * uint64_t(n)) >> 32); }

  // Approximately standard normal: the Irwin-Hall sum of 12 uniforms minus 6 (mean 0,
  // variance 1, support [-6, 6]); exact arithmetic only, unlike Box-Muller's log and cos.
  double gaussian() {
    double sum = 0.0;
    for (int i = 0; i < 12; ++i) sum += uniform();
    return sum - 6.0;
  }

 private:
  uint64_t state_;
};

// A stateless hash of a few integers to a uniform double in [0, 1) (lattice noise, keyed
// streams): one SplitMix64 step over the combined key.
inline double hash_uniform(uint64_t a, uint64_t b, uint64_t c) {
  SplitMix64 g(a * 0x9e3779b97f4a7c15ull ^ (b + 0x632be59bd9b4e019ull) * 0xd1b54a32d192ed03ull ^
               (c + 0x7f4a7c159e3779b9ull) * 0xaef17502108ef2d9ull);
  return g.uniform();
}

}  // namespace cb::gen
