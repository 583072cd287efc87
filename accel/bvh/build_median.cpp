// Object-median builder (Kay–Kajiya style baseline): split every range at the median centroid
// on the longest axis until it fits a leaf.
#include "bvh/top_down.hpp"

namespace cb {

BuildTree build_median(std::vector<BuildPrim> prims, const BuildSettings& s) {
  return build_top_down(prims, s, [&s](std::span<BuildPrim> range, const Box3&) -> uint32_t {
    return range.size() <= s.leaf_size ? 0 : split_at_median(range);
  });
}

}  // namespace cb
