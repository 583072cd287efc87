// One slab test of all W child boxes of a wide node, written once against a lane set
// (bvh/wide_lanes.hpp: scalar, SSE, AVX2, AVX-512). Every lane performs the very operations of
// the scalar slab_test (core/ray_box.hpp) in the same order — subtract, multiply,
// NaN-discarding max/min, near and far scaled by kSlabNearScale and kSlabFarScale — so hit
// masks and entry distances are bit-identical on every ISA and counted decisions do not depend
// on the machine.
#pragma once

#include <cstdint>

#include "bvh/wide_bvh.hpp"
#include "bvh/wide_lanes.hpp"
#include "core/ray_box.hpp"

namespace cb {

// Returns the bit mask of children whose box the ray enters within [tmin, tmax]; their entry
// distances are written to tnear[0..W).
template <int W, class L = DefaultLanes<W>>
[[gnu::always_inline]] inline uint32_t intersect_children(const WideNode<W>& n, const PreparedRay& r, float tmax,
                                   float* tnear) {
  static_assert(L::width == W);
  using V = typename L::V;
  V t0 = L::splat(r.tmin), t1 = L::splat(tmax);
  const V scale = L::splat(kSlabFarScale), near_scale = L::splat(kSlabNearScale);
  for (int a = 0; a < 3; ++a) {
    const float* near_plane = r.sign[a] ? n.hi[a] : n.lo[a];
    const float* far_plane = r.sign[a] ? n.lo[a] : n.hi[a];
    const V o = L::splat(r.org[a]), inv = L::splat(r.inv_dir[a]);
    const V tn = L::mul(L::sub(L::load(near_plane), o), inv);
    const V tf = L::mul(L::sub(L::load(far_plane), o), inv);
    t0 = L::max_keep(L::mul(tn, near_scale), t0);
    t1 = L::min_keep(L::mul(tf, scale), t1);
  }
  L::store(tnear, t0);
  return L::le_mask(t0, t1);
}

}  // namespace cb
