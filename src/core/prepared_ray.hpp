// A ray with the per-ray constants the exact kernels need, computed once per query: the
// reciprocal direction and its signs (slab test) and the shear of the watertight triangle test
// (Woop, Benthin & Wald 2013).
#pragma once

#include <cmath>
#include <cstdint>

#if defined(__SSE2__)
#include <immintrin.h>
#endif

#include "core/ray.hpp"

namespace cb {

struct PreparedRay {
  Vec3 org, dir, inv_dir;
  float tmin, tmax;
  int sign[3];          // 1 where the direction component is negative (or -0)
  int kx, ky, kz;       // kz: dominant axis; kx, ky chosen to keep the winding
  float sx, sy, sz;     // shear constants

  // The axes are chosen by table lookups rather than branches, and the five divisions are done
  // two SIMD divisions at a time: incoherent rays (diffuse bounces) take the branches of
  // max_dimension and the winding swap at random, and a profile of tetra-s6's diffuse rays put
  // the mispredictions and the serial divisions at 5-8% of the bvh's time. The values are the
  // same: max_dimension's comparisons, the same kx/ky rule, and per-lane IEEE divisions of the
  // same operands (a SIMD division is lane by lane the scalar one).
  explicit PreparedRay(const Ray& r) : org(r.org), dir(r.dir), tmin(r.tmin), tmax(r.tmax) {
    for (int i = 0; i < 3; ++i) sign[i] = std::signbit(dir[i]) ? 1 : 0;
    // max_dimension(|dir|): v.x > v.y ? (v.x > v.z ? 0 : 2) : (v.y > v.z ? 1 : 2), tabulated
    // by its three comparisons.
    const float ax = std::fabs(dir.x), ay = std::fabs(dir.y), az = std::fabs(dir.z);
    const unsigned cmp = unsigned(ax > ay) | unsigned(ax > az) << 1 | unsigned(ay > az) << 2;
    // bit 0: x > y; then x > z decides (bit 1), else y > z (bit 2).
    static constexpr int8_t kDominant[8] = {2, 2, 2, 0, 1, 2, 1, 0};
    kz = kDominant[cmp];
    // kx = kz + 1, ky = kx + 1 (mod 3), swapped when dir[kz] < 0 (to keep the winding).
    static constexpr int8_t kNext[2][3][2] = {{{1, 2}, {2, 0}, {0, 1}}, {{2, 1}, {0, 2}, {1, 0}}};
    // Indexed through a plain array: glm's operator[] is a switch, which GCC compiles to the
    // very branches this avoids.
    const float d[3] = {dir.x, dir.y, dir.z};
    const int neg = d[kz] < 0.0f ? 1 : 0;
    kx = kNext[neg][kz][0];
    ky = kNext[neg][kz][1];
    alignas(16) float iv[4];
#if defined(__SSE2__)
    const __m128 inv = _mm_div_ps(_mm_set1_ps(1.0f), _mm_set_ps(1.0f, d[2], d[1], d[0]));
    const __m128 shear = _mm_div_ps(_mm_set_ps(1.0f, 1.0f, d[ky], d[kx]), _mm_set1_ps(d[kz]));
    alignas(16) float sh[4];
    _mm_store_ps(iv, inv);
    _mm_store_ps(sh, shear);
    sx = sh[0];
    sy = sh[1];
#else
    for (int i = 0; i < 3; ++i) iv[i] = 1.0f / d[i];
    sx = d[kx] / d[kz];
    sy = d[ky] / d[kz];
#endif
    inv_dir = Vec3(iv[0], iv[1], iv[2]);  // ±inf for a zero component; the slab test copes
    sz = iv[kz];  // 1 / dir[kz], already divided out above
  }
};

}  // namespace cb
