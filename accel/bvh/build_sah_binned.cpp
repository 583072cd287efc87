// Binned SAH builder (Wald 2007): centroids are binned on each axis and the best of the
// bins-1 planes per axis is chosen by the surface area heuristic. All three axes are binned in
// one pass over the range (in parallel chunks for large ranges: bins merge exactly, so the
// choice is the same for any thread count), and the range is partitioned in place.
#include <algorithm>
#include <array>
#include <bit>

#if defined(__SSE4_1__)
#include <immintrin.h>
#endif

#include "bvh/top_down.hpp"

namespace cb {
namespace {

struct Bin {
  Box3 box;
  uint32_t count = 0;
};

// Bins for the three axes with room for `Cap` per axis: sized at compile time so that no node
// allocates, and small for the default bin count (every one is initialised per node).
template <uint32_t Cap>
struct AxisBins {
  std::array<std::array<Bin, Cap>, 3> bin;
};

#if defined(__SSE4_1__)
// The binning pass in vector registers: one primitive's box corners and centroid as three
// 4-float rows (the 4th lane padding), so that one load, one division for the three axes' bin
// numbers and one min/max per corner replace three scalar passes over the range. Every value
// is the one the scalar pass computed: the bin number is the same division-then-scale per lane
// (IEEE, no contraction), and _mm_min_ps(p, acc) / _mm_max_ps(p, acc) pick exactly what
// glm::min(acc, p) / glm::max(acc, p) pick, signed zeros included. So the tree is unchanged.
struct alignas(16) SimdBox {
  float lo[4] = {kInf, kInf, kInf, kInf};
  float hi[4] = {-kInf, -kInf, -kInf, -kInf};
  Box3 box3() const { return Box3{Vec3(lo[0], lo[1], lo[2]), Vec3(hi[0], hi[1], hi[2])}; }
};

template <uint32_t Cap>
struct SimdAxisBins {
  std::array<std::array<SimdBox, Cap>, 3> box;
  std::array<std::array<uint32_t, Cap>, 3> count{};
};

// The same bins left uninitialised: a small range initialises only the bins it touches (their
// bits in the occupied masks), since most of a small range's bins stay empty.
struct alignas(16) RawBox {
  float lo[4], hi[4];
  Box3 box3() const { return Box3{Vec3(lo[0], lo[1], lo[2]), Vec3(hi[0], hi[1], hi[2])}; }
};
template <uint32_t Cap>
struct LazyAxisBins {
  std::array<std::array<RawBox, Cap>, 3> box;
  std::array<std::array<uint32_t, Cap>, 3> count;
};
#endif

class BinnedSplit {
 public:
  BinnedSplit(const PrimArrays& prims, const BuildSettings& s) : p_(prims), s_(s) {}

  uint32_t operator()(std::span<uint32_t> range, uint32_t, const RangeBounds& rb) const {
    if (s_.bins <= 16) return split<16>(range, rb);
    if (s_.bins <= 32) return split<32>(range, rb);
    if (s_.bins <= 64) return split<64>(range, rb);
    return split<256>(range, rb);  // the registry's upper bound on `bins`
  }

 private:
  template <uint32_t Cap>
  uint32_t split(std::span<uint32_t> range, const RangeBounds& rb) const {
    const Box3& cb = rb.centroids;
    const uint32_t n = uint32_t(range.size());
    const uint32_t nb = s_.bins;
    Vec3 lo = cb.lo, ext = cb.hi - cb.lo;
    bool live[3];
    for (int a = 0; a < 3; ++a) live[a] = ext[a] > 0.0f;
    if (!live[0] && !live[1] && !live[2]) return 0;  // no axis separates the centroids

    double best_cost = kInf;
    int best_axis = -1;
    uint32_t best_plane = 0;
    const double inv_area = 1.0 / std::max(rb.box.surface_area(), 1e-30f);
#if defined(__SSE4_1__)
    if constexpr (Cap <= 64) {
      // Occupied bins as bit masks: the sweeps visit those only, and small ranges initialise
      // only the bins they touch.
      uint64_t mask[3] = {0, 0, 0};
      if (n <= kLazyRange) {
        LazyAxisBins<Cap> bins;
        lazy_bins(range, lo, ext, live, bins, mask);
        choose_plane(bins, mask, live, inv_area, best_cost, best_axis, best_plane);
      } else {
        const SimdAxisBins<Cap> bins = simd_bins<Cap>(range, lo, ext, live);
        for (int a = 0; a < 3; ++a)
          for (uint32_t i = 0; i < nb; ++i)
            if (bins.count[a][i] != 0) mask[a] |= uint64_t(1) << i;
        choose_plane(bins, mask, live, inv_area, best_cost, best_axis, best_plane);
      }
    } else {
      const SimdAxisBins<Cap> bins = simd_bins<Cap>(range, lo, ext, live);
      const auto bin_count = [&bins](int a, uint32_t i) { return bins.count[a][i]; };
      const auto bin_box = [&bins](int a, uint32_t i) { return bins.box[a][i].box3(); };
#else
    {
      const auto scan = [&](std::span<const uint32_t> r, AxisBins<Cap>& acc) {
        for (int a = 0; a < 3; ++a) {
          if (!live[a]) continue;
          for (uint32_t i : r) {
            Bin& b = acc.bin[a][bin_of(p_.centroid(a, i), lo[a], ext[a])];
            b.box.extend(p_.box_of(i));
            b.count++;
          }
        }
      };
      const auto merge = [nb](AxisBins<Cap> x, const AxisBins<Cap>& y) {
        for (int a = 0; a < 3; ++a)
          for (uint32_t i = 0; i < nb; ++i) {
            x.bin[a][i].box.extend(y.bin[a][i].box);
            x.bin[a][i].count += y.bin[a][i].count;
          }
        return x;
      };
      const AxisBins<Cap> bins = reduce_range<AxisBins<Cap>>(range, scan, merge);

      const auto bin_count = [&bins](int a, uint32_t i) { return bins.bin[a][i].count; };
      const auto bin_box = [&bins](int a, uint32_t i) { return bins.bin[a][i].box; };
#endif

      std::array<float, Cap> right_area;
      std::array<uint32_t, Cap> right_count;
      for (int axis = 0; axis < 3; ++axis) {
        if (!live[axis]) continue;
        // Empty bins are skipped in both sweeps (most are, in the many small nodes near the
        // leaves, where this evaluation used to cost more than the binning): past an empty bin
        // the right side's area and count are those of the plane after it, and the plane after
        // an empty bin has the cost of the plane before it, which the strict `<` below already
        // preferred. So the chosen plane, and the tree, are the same as with every plane tried.
        Box3 acc;
        uint32_t count = 0;
        float area = 0.0f;  // the empty box's
        for (uint32_t i = nb - 1; i > 0; --i) {
          if (bin_count(axis, i) != 0) {
            acc.extend(bin_box(axis, i));
            count += bin_count(axis, i);
            area = acc.surface_area();
          }
          right_area[i] = area;
          right_count[i] = count;
        }
        acc = Box3{};
        count = 0;
        for (uint32_t i = 0; i + 1 < nb; ++i) {  // plane between bins i and i+1
          if (bin_count(axis, i) == 0) continue;
          acc.extend(bin_box(axis, i));
          count += bin_count(axis, i);
          if (count == 0 || count == n) continue;
          const double cost = s_.traversal_cost + s_.intersection_cost * inv_area *
                                                      (double(acc.surface_area()) * count +
                                                       double(right_area[i + 1]) * right_count[i + 1]);
          if (cost < best_cost) {
            best_cost = cost;
            best_axis = axis;
            best_plane = i;
          }
        }
      }
    }
    if (best_axis < 0) return 0;  // every centroid in one bin: the builder decides
    if (n <= s_.leaf_size && best_cost >= double(s_.intersection_cost) * n) return 0;
    const PackedPrim* row = p_.row.data();
    const float blo = lo[best_axis], bext = ext[best_axis];
    auto mid = std::partition(range.begin(), range.end(), [&](uint32_t i) {
      return bin_of(row[i].c[best_axis], blo, bext) <= best_plane;
    });
    return uint32_t(mid - range.begin());
  }

#if defined(__SSE4_1__)
  // Ranges up to this size bin into LazyAxisBins.
  static constexpr uint32_t kLazyRange = 64;

  // A bin's first primitive initialises it to the empty box before extending it, so every bin
  // touched holds exactly what the fully initialised pass gives it.
  template <uint32_t Cap>
  void lazy_bins(std::span<const uint32_t> range, Vec3 lo, Vec3 ext, const bool live[3],
                 LazyAxisBins<Cap>& bins, uint64_t mask[3]) const {
    const __m128 vlo = _mm_setr_ps(lo.x, lo.y, lo.z, 0.0f);
    const __m128 vext = _mm_setr_ps(live[0] ? ext.x : 1.0f, live[1] ? ext.y : 1.0f,
                                    live[2] ? ext.z : 1.0f, 1.0f);
    const __m128 vbins = _mm_set1_ps(float(s_.bins));
    const __m128i vlast = _mm_set1_epi32(int(s_.bins - 1));
    const __m128 inf = _mm_set1_ps(kInf), neg_inf = _mm_set1_ps(-kInf);
    const PackedPrim* packed = p_.row.data();
    alignas(16) uint32_t k[4];
    for (uint32_t i : range) {
      const PackedPrim& q = packed[i];
      const __m128 plo = _mm_load_ps(q.lo), phi = _mm_load_ps(q.hi);
      const __m128 f = _mm_mul_ps(_mm_div_ps(_mm_sub_ps(_mm_load_ps(q.c), vlo), vext), vbins);
      _mm_store_si128(reinterpret_cast<__m128i*>(k),
                      _mm_min_epi32(_mm_cvttps_epi32(_mm_max_ps(f, _mm_setzero_ps())), vlast));
      for (int a = 0; a < 3; ++a) {
        RawBox& b = bins.box[a][k[a]];
        const uint64_t bit = uint64_t(1) << k[a];
        __m128 blo = inf, bhi = neg_inf;
        uint32_t c = 0;
        if (mask[a] & bit) {
          blo = _mm_load_ps(b.lo), bhi = _mm_load_ps(b.hi);
          c = bins.count[a][k[a]];
        }
        mask[a] |= bit;
        _mm_store_ps(b.lo, _mm_min_ps(plo, blo));
        _mm_store_ps(b.hi, _mm_max_ps(phi, bhi));
        bins.count[a][k[a]] = c + 1;
      }
    }
  }

  // The split's plane choice visiting only the occupied bins (bits of `mask`, bins < 64), in
  // the order, with the cost expression and the strict `<` of the all-bins sweeps (split, for
  // bins > 64): there, past an empty bin the right side's area and count are those of the next
  // occupied bin's, and an empty bin's plane ties the one before it, so neither sweep's result
  // depends on the empty bins, and the plane, and the tree, are the same.
  template <class Bins>
  void choose_plane(const Bins& bins, const uint64_t mask[3], const bool live[3], double inv_area, double& best_cost, int& best_axis,
                    uint32_t& best_plane) const {
    std::array<float, 64> right_area;  // by bin: the occupied bins from it on
    std::array<uint32_t, 64> right_count;
    for (int axis = 0; axis < 3; ++axis) {
      if (!live[axis]) continue;
      const uint64_t m = mask[axis];
      Box3 acc;
      uint32_t count = 0;
      for (uint64_t r = m; r & (r - 1);) {  // down to the second lowest occupied bin
        const int b = 63 - std::countl_zero(r);
        r &= ~(uint64_t(1) << b);
        acc.extend(bins.box[axis][b].box3());
        count += bins.count[axis][b];
        right_area[b] = acc.surface_area();
        right_count[b] = count;
      }
      acc = Box3{};
      count = 0;
      for (uint64_t l = m; l & (l - 1);) {  // up to the second highest: the plane after each
        const int b = std::countr_zero(l);
        l &= l - 1;
        const int next = std::countr_zero(l);
        acc.extend(bins.box[axis][b].box3());
        count += bins.count[axis][b];
        const double cost = s_.traversal_cost + s_.intersection_cost * inv_area *
                                                    (double(acc.surface_area()) * count +
                                                     double(right_area[next]) * right_count[next]);
        if (cost < best_cost) {
          best_cost = cost;
          best_axis = axis;
          best_plane = uint32_t(b);
        }
      }
    }
  }

  template <uint32_t Cap>
  SimdAxisBins<Cap> simd_bins(std::span<const uint32_t> range, Vec3 lo, Vec3 ext,
                              const bool live[3]) const {
    // A dead axis (all centroids equal) divides by 1 into bin 0 and is never evaluated.
    const __m128 vlo = _mm_setr_ps(lo.x, lo.y, lo.z, 0.0f);
    const __m128 vext = _mm_setr_ps(live[0] ? ext.x : 1.0f, live[1] ? ext.y : 1.0f,
                                    live[2] ? ext.z : 1.0f, 1.0f);
    const __m128 vbins = _mm_set1_ps(float(s_.bins));
    const __m128i vlast = _mm_set1_epi32(int(s_.bins - 1));
    const PackedPrim* packed = p_.row.data();
    const auto scan = [&](std::span<const uint32_t> r, SimdAxisBins<Cap>& acc) {
      alignas(16) uint32_t k[4];
      for (uint32_t i : r) {
        const PackedPrim& q = packed[i];
        const __m128 plo = _mm_load_ps(q.lo), phi = _mm_load_ps(q.hi);
        // bin_of per lane: max(f, 0) maps -0 and negatives to 0 as the scalar clamp does.
        const __m128 f = _mm_mul_ps(_mm_div_ps(_mm_sub_ps(_mm_load_ps(q.c), vlo), vext), vbins);
        _mm_store_si128(reinterpret_cast<__m128i*>(k),
                        _mm_min_epi32(_mm_cvttps_epi32(_mm_max_ps(f, _mm_setzero_ps())), vlast));
        for (int a = 0; a < 3; ++a) {
          SimdBox& b = acc.box[a][k[a]];
          _mm_store_ps(b.lo, _mm_min_ps(plo, _mm_load_ps(b.lo)));
          _mm_store_ps(b.hi, _mm_max_ps(phi, _mm_load_ps(b.hi)));
          acc.count[a][k[a]]++;
        }
      }
    };
    const uint32_t nb = s_.bins;
    const auto merge = [nb](SimdAxisBins<Cap> x, const SimdAxisBins<Cap>& y) {
      for (int a = 0; a < 3; ++a)
        for (uint32_t i = 0; i < nb; ++i) {
          // Same operand order as Box3::extend (glm::min(x, y) picks y only when y < x).
          _mm_store_ps(x.box[a][i].lo, _mm_min_ps(_mm_load_ps(y.box[a][i].lo), _mm_load_ps(x.box[a][i].lo)));
          _mm_store_ps(x.box[a][i].hi, _mm_max_ps(_mm_load_ps(y.box[a][i].hi), _mm_load_ps(x.box[a][i].hi)));
          x.count[a][i] += y.count[a][i];
        }
      return x;
    };
    return reduce_range<SimdAxisBins<Cap>>(range, scan, merge);
  }
#endif

  // The bin of a centroid; the arithmetic must stay exactly this (division, then scale), since
  // the tree and with it the golden counts depend on it.
  uint32_t bin_of(float c, float lo, float ext) const {
    const float f = (c - lo) / ext * float(s_.bins);
    return std::min(uint32_t(std::max(f, 0.0f)), s_.bins - 1);
  }
  const PrimArrays& p_;
  const BuildSettings& s_;
};

}  // namespace

BuildTree build_sah_binned(std::span<const BuildPrim> input, const BuildSettings& s) {
  const PrimArrays prims(input);
  return build_top_down(prims, s, BinnedSplit(prims, s));
}

}  // namespace cb
