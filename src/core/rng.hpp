// Counter-based random numbers: a stream is named by a key (pixel, sample, bounce, purpose) and
// its n-th number is a hash of key and n (SplitMix64's finaliser), so every Monte Carlo decision
// is reproducible no matter which thread takes which pixel, and no state is shared.
#pragma once

#include <cstdint>

namespace cb {

// SplitMix64's output function: a bijective 64-bit mix with good avalanche.
constexpr uint64_t mix64(uint64_t z) {
  z += 0x9E3779B97F4A7C15ull;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

struct RngKey {
  uint32_t pixel = 0, sample = 0, bounce = 0, purpose = 0;
};

class Rng {
 public:
  explicit constexpr Rng(RngKey k, uint64_t seed = 0)
      : key_(mix64(mix64((uint64_t(k.pixel) << 32 | k.sample) ^ seed) ^
                   (uint64_t(k.bounce) << 32 | k.purpose))) {}

  // The next number of the stream, uniform on [0, 1) with 24 bits (exact in float).
  constexpr float uniform() { return float(bits() >> 40) * 0x1p-24f; }
  constexpr uint64_t bits() { return mix64(key_ ^ mix64(counter_++)); }

 private:
  uint64_t key_;
  uint64_t counter_ = 0;
};

}  // namespace cb
