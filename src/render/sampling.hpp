// Sample placement for the Monte Carlo integrators: stratified (jittered) points in the unit
// square for any count, a storage-free random permutation of strata, and the warps to disks,
// hemispheres and Phong lobes with their densities.
#pragma once

#include <cstdint>

#include "core/math.hpp"

namespace cb {

// The grid of `n` strata: cols × rows = n with cols the largest divisor of n not above √n
// (a prime n is 1 × n: stratified along one axis only).
struct StrataGrid {
  uint32_t cols = 1, rows = 1;
  explicit StrataGrid(uint32_t n);
};

// A point in stratum `stratum` (row-major) of the grid for `n`, placed within it by `jitter`
// ∈ [0,1)²; jitter (0.5, 0.5) gives the stratum centre.
Vec2 stratified(uint32_t stratum, uint32_t n, Vec2 jitter);

// A permutation of [0, n) chosen by `seed`, evaluated one index at a time (cycle walking over a
// bijective hash of the next power of two), so strata can be shuffled without storage.
uint32_t permute_index(uint32_t i, uint32_t n, uint32_t seed);

// Stratum `index` of `total` after a shuffle chosen by `seed`, jittered within it.
inline Vec2 shuffled_stratum(uint32_t index, uint32_t total, uint32_t seed, Vec2 jitter) {
  return stratified(permute_index(index, total, seed), total, jitter);
}

// Uniform on the unit disk (Shirley–Chiu concentric map, which keeps strata compact).
Vec2 concentric_disk(Vec2 u);

// An orthonormal frame whose z axis is the unit vector `z`.
struct Frame {
  Vec3 x, y, z;
  explicit Frame(Vec3 z_axis);
  Vec3 to_world(Vec3 local) const { return local.x * x + local.y * y + local.z * z; }
};

// Direction about unit `axis` with density (e+1)/(2π)·cos^e(angle to axis) on the hemisphere
// around it: e = 1 is the cosine-weighted hemisphere, larger e a narrower Phong lobe.
Vec3 sample_phong_lobe(Vec3 axis, float exponent, Vec2 u);
float phong_lobe_pdf(float cos_to_axis, float exponent);

// Uniform direction on the hemisphere around unit `n` (density 1/(2π)).
Vec3 sample_uniform_hemisphere(Vec3 n, Vec2 u);

// A direction in a Phong lobe of exponent `exponent` about `axis`, on the side of the surface
// that `side` (unit) points to, and its Monte Carlo weight lobe / density: importance sampling
// draws from the lobe itself (weight 1, or 0 below the surface), `uniform` draws uniformly from
// the hemisphere about `side` (weight (e+1)·cos^e).
struct LobeSample {
  Vec3 dir{0.0f};
  float weight = 0.0f;
};
LobeSample sample_lobe(Vec3 axis, Vec3 side, float exponent, bool uniform, Vec2 u);

}  // namespace cb
