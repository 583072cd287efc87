// One slab test of all W child boxes of a wide node: AVX2 for W = 8, SSE for W = 4, and a
// portable loop otherwise. Every lane performs the very operations of the scalar slab_test
// (core/ray_box.hpp) in the same order — subtract, multiply, NaN-discarding max/min (the x86
// max/min return their second operand on NaN, as max_keep/min_keep do), near and far scaled by
// kSlabNearScale and kSlabFarScale — so hit masks and entry distances are bit-identical on
// every ISA and counted decisions do not depend on the machine.
#pragma once

#include <cstdint>

#if defined(__AVX2__) || defined(__SSE4_1__)
#include <immintrin.h>
#endif

#include "bvh/wide_bvh.hpp"
#include "core/ray_box.hpp"

namespace cb {

// Returns the bit mask of children whose box the ray enters within [tmin, tmax]; their entry
// distances are written to tnear[0..W).
template <int W>
inline uint32_t intersect_children_portable(const WideNode<W>& n, const PreparedRay& r,
                                            float tmax, float* tnear) {
  uint32_t mask = 0;
  for (int i = 0; i < W; ++i) {
    float t0 = r.tmin, t1 = tmax;
    for (int a = 0; a < 3; ++a) {
      const float near = ((r.sign[a] ? n.hi[a][i] : n.lo[a][i]) - r.org[a]) * r.inv_dir[a];
      const float far = ((r.sign[a] ? n.lo[a][i] : n.hi[a][i]) - r.org[a]) * r.inv_dir[a];
      t0 = max_keep(near * kSlabNearScale, t0);
      t1 = min_keep(far * kSlabFarScale, t1);
    }
    tnear[i] = t0;
    mask |= uint32_t(t0 <= t1) << i;
  }
  return mask;
}

template <int W>
inline uint32_t intersect_children(const WideNode<W>& n, const PreparedRay& r, float tmax,
                                   float* tnear) {
#if defined(__AVX2__)
  if constexpr (W == 8) {
    __m256 t0 = _mm256_set1_ps(r.tmin), t1 = _mm256_set1_ps(tmax);
    const __m256 scale = _mm256_set1_ps(kSlabFarScale);
    const __m256 near_scale = _mm256_set1_ps(kSlabNearScale);
    for (int a = 0; a < 3; ++a) {
      const float* near_plane = r.sign[a] ? n.hi[a] : n.lo[a];
      const float* far_plane = r.sign[a] ? n.lo[a] : n.hi[a];
      const __m256 o = _mm256_set1_ps(r.org[a]), inv = _mm256_set1_ps(r.inv_dir[a]);
      const __m256 tn = _mm256_mul_ps(_mm256_sub_ps(_mm256_load_ps(near_plane), o), inv);
      const __m256 tf = _mm256_mul_ps(_mm256_sub_ps(_mm256_load_ps(far_plane), o), inv);
      t0 = _mm256_max_ps(_mm256_mul_ps(tn, near_scale), t0);
      t1 = _mm256_min_ps(_mm256_mul_ps(tf, scale), t1);
    }
    _mm256_storeu_ps(tnear, t0);
    return uint32_t(_mm256_movemask_ps(_mm256_cmp_ps(t0, t1, _CMP_LE_OQ)));
  }
#endif
#if defined(__SSE4_1__)
  if constexpr (W == 4) {
    __m128 t0 = _mm_set1_ps(r.tmin), t1 = _mm_set1_ps(tmax);
    const __m128 scale = _mm_set1_ps(kSlabFarScale);
    const __m128 near_scale = _mm_set1_ps(kSlabNearScale);
    for (int a = 0; a < 3; ++a) {
      const float* near_plane = r.sign[a] ? n.hi[a] : n.lo[a];
      const float* far_plane = r.sign[a] ? n.lo[a] : n.hi[a];
      const __m128 o = _mm_set1_ps(r.org[a]), inv = _mm_set1_ps(r.inv_dir[a]);
      const __m128 tn = _mm_mul_ps(_mm_sub_ps(_mm_load_ps(near_plane), o), inv);
      const __m128 tf = _mm_mul_ps(_mm_sub_ps(_mm_load_ps(far_plane), o), inv);
      t0 = _mm_max_ps(_mm_mul_ps(tn, near_scale), t0);
      t1 = _mm_min_ps(_mm_mul_ps(tf, scale), t1);
    }
    _mm_storeu_ps(tnear, t0);
    return uint32_t(_mm_movemask_ps(_mm_cmple_ps(t0, t1)));
  }
#endif
  return intersect_children_portable<W>(n, r, tmax, tnear);
}

}  // namespace cb
