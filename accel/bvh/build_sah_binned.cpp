// Binned SAH builder (Wald 2007): centroids are binned on each axis and the best of the
// bins-1 planes per axis is chosen by the surface area heuristic.
#include <algorithm>
#include <vector>

#include "bvh/top_down.hpp"

namespace cb {
namespace {

struct Bin {
  Box3 box;
  uint32_t count = 0;
};

class BinnedSplit {
 public:
  explicit BinnedSplit(const BuildSettings& s) : s_(s) {}

  uint32_t operator()(std::span<BuildPrim> range, const Box3& box) const {
    const Box3 cb = centroid_bounds_of(range);
    const uint32_t n = uint32_t(range.size());
    const uint32_t nb = s_.bins;
    double best_cost = kInf;
    int best_axis = -1;
    uint32_t best_plane = 0;
    const double inv_area = 1.0 / std::max(box.surface_area(), 1e-30f);
    std::vector<Bin> bins(nb);
    std::vector<float> right_area(nb);
    std::vector<uint32_t> right_count(nb);
    for (int axis = 0; axis < 3; ++axis) {
      const float lo = cb.lo[axis], ext = cb.hi[axis] - cb.lo[axis];
      if (!(ext > 0.0f)) continue;
      std::fill(bins.begin(), bins.end(), Bin{});
      for (const BuildPrim& p : range) {
        const uint32_t b = bin_of(p.centroid[axis], lo, ext);
        bins[b].box.extend(p.box);
        bins[b].count++;
      }
      Box3 acc;
      uint32_t count = 0;
      for (uint32_t i = nb - 1; i > 0; --i) {
        acc.extend(bins[i].box);
        count += bins[i].count;
        right_area[i] = acc.surface_area();
        right_count[i] = count;
      }
      acc = Box3{};
      count = 0;
      for (uint32_t i = 0; i + 1 < nb; ++i) {  // plane between bins i and i+1
        acc.extend(bins[i].box);
        count += bins[i].count;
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
    if (best_axis < 0) return 0;  // no axis separates the centroids: the builder decides
    if (n <= s_.leaf_size && best_cost >= double(s_.intersection_cost) * n) return 0;
    const float lo = cb.lo[best_axis], ext = cb.hi[best_axis] - cb.lo[best_axis];
    auto mid = std::partition(range.begin(), range.end(), [&](const BuildPrim& p) {
      return bin_of(p.centroid[best_axis], lo, ext) <= best_plane;
    });
    return uint32_t(mid - range.begin());
  }

 private:
  uint32_t bin_of(float c, float lo, float ext) const {
    const float f = (c - lo) / ext * float(s_.bins);
    return std::min(uint32_t(std::max(f, 0.0f)), s_.bins - 1);
  }
  const BuildSettings& s_;
};

}  // namespace

BuildTree build_sah_binned(std::vector<BuildPrim> prims, const BuildSettings& s) {
  return build_top_down(prims, s, BinnedSplit(s));
}

}  // namespace cb
