// Laying a tree's leaves out in SIMD blocks (accel/bvh/wide/leaf_blocks.hpp says how and why).
#include "accel/bvh/wide/leaf_blocks.hpp"

namespace cb {

LeafBlocks block_leaves(const PrimitiveSet& prims, const LeafItems& items,
                        std::vector<uint32_t>& refs, std::span<const LeafRange> leaves) {
  enum class Slot : uint8_t { padding, item, quad_second };
  std::vector<uint32_t> padded, rest;
  std::vector<Slot> slot;
  std::vector<uint32_t*> rest_firsts;  // the leaves in `rest`: offset there, until it is placed
  reserve_huge(padded, refs.size() + refs.size() / 4);
  reserve_huge(slot, refs.size() + refs.size() / 4);
  auto pad_to_block = [&] {
    while (padded.size() % kLeafBlock != 0) padded.push_back(0u), slot.push_back(Slot::padding);
  };
  LeafBlocks out;
  // Moves a leaf to the end of `padded` (count becomes its number of lanes) or of `rest`.
  auto relocate = [&](uint32_t& first, uint32_t& count) {
    const auto leaf = std::span<const uint32_t>(refs).subspan(first, count);
    if (!worth_blocks(prims, leaf)) {
      ++out.scalar_leaves;
      first = uint32_t(rest.size());
      rest.insert(rest.end(), leaf.begin(), leaf.end());
      rest_firsts.push_back(&first);
      return;
    }
    ++out.block_leaves;
    const std::size_t lanes = leaf_lanes(prims, leaf);
    const std::size_t lane = padded.size() % kLeafBlock;
    if (lane != 0 && (lanes > kLeafBlock || lane + lanes > kLeafBlock)) pad_to_block();
    const std::size_t at = padded.size();
    for (const uint32_t id : leaf) {
      const bool quad = is_block_quad(prims, id);
      if (quad && padded.size() % kLeafBlock == kLeafBlock - 1) pad_to_block();
      padded.push_back(id), slot.push_back(Slot::item);
      if (quad) padded.push_back(id), slot.push_back(Slot::quad_second);
    }
    first = uint32_t(at);
    count = uint32_t(padded.size() - at);
  };
  for (const LeafRange& l : leaves) relocate(*l.first, *l.count);
  pad_to_block();
  const std::vector<LeafTriangle> tris = leaf_triangles(prims, padded);
  reserve_huge(out.blocks, padded.size() / kLeafBlock);
  out.blocks.resize(padded.size() / kLeafBlock);
  for (std::size_t p = 0; p < padded.size(); ++p) {
    // A padding lane stays zero: never valid, it is never tested.
    if (slot[p] != Slot::item) continue;
    TriangleBlock& b = out.blocks[p / kLeafBlock];
    const uint32_t lane = uint32_t(p % kLeafBlock), id = padded[p];
    b.item_mask |= uint8_t(1u << lane);
    if (LeafItems::is_triangle_of(id))
      b.set_split_lane(lane, items.triangle_of(id));
    else if (is_block_quad(prims, id))
      b.set_quad_lanes(lane, prims.polygon_triangles(id));
    else if (is_sphere_ref(prims, id))
      b.set_sphere_lane(lane, prims.sphere(id));
    else if (is_cone_ref(prims, id))
      b.set_cone_lane(lane, prims.cone(id)), ++out.block_cones;
    else
      b.set_lane(lane, tris[p]);
  }
  out.block_slots = uint32_t(padded.size());
  for (uint32_t* first : rest_firsts) *first += out.block_slots;
  out.scalar = leaf_triangles(prims, rest);
  padded.insert(padded.end(), rest.begin(), rest.end());
  refs = std::move(padded);
  return out;
}

}  // namespace cb
