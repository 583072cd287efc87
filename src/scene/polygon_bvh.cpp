#include "scene/polygon_bvh.hpp"

#include <algorithm>
#include <tuple>

namespace cb {
namespace {

Box3 box_of(const TriangleData& t) {
  Box3 b;
  b.extend(t.v0);
  b.extend(t.v1);
  b.extend(t.v2);
  return b;
}

void build(std::span<TriangleData> tris, std::vector<PolyNode>& nodes, uint32_t first) {
  Box3 box, centres;
  for (const TriangleData& t : tris) {
    box.extend(box_of(t));
    centres.extend((t.v0 + t.v1 + t.v2) / 3.0f);
  }
  const uint32_t index = uint32_t(nodes.size());
  nodes.push_back({box, first, 0});
  if (tris.size() <= 2) {
    nodes[index].count = uint32_t(tris.size());
    return;
  }
  const int axis = max_dimension(centres.extent());
  const std::size_t mid = tris.size() / 2;
  std::nth_element(tris.begin(), tris.begin() + mid, tris.end(),
                   [axis](const TriangleData& a, const TriangleData& b) {
                     const float ca = a.v0[axis] + a.v1[axis] + a.v2[axis];
                     const float cb = b.v0[axis] + b.v1[axis] + b.v2[axis];
                     if (ca != cb) return ca < cb;
                     // Deterministic on ties: compare the vertices themselves.
                     return std::tie(a.v0.x, a.v0.y, a.v0.z) < std::tie(b.v0.x, b.v0.y, b.v0.z);
                   });
  build(tris.subspan(0, mid), nodes, first);
  nodes[index].offset = uint32_t(nodes.size());
  build(tris.subspan(mid), nodes, first + uint32_t(mid));
}

}  // namespace

std::vector<PolyNode> build_polygon_bvh(std::span<TriangleData> tris) {
  std::vector<PolyNode> nodes;
  nodes.reserve(2 * tris.size());
  build(tris, nodes, 0);
  return nodes;
}

}  // namespace cb
