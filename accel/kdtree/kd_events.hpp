// The event lists of the O(N log N) SAH kd-tree build (Wald & Havran 2006): per axis, the
// starts and ends (or one planar event) of every primitive's clipped bounds in a node, sorted
// once at the root and kept sorted as they are handed down to the children.
#pragma once

#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include "core/bounds.hpp"
#include "scene/primitive_set.hpp"

namespace cb {

// 8 bytes: the lists are the build's main memory traffic.
struct KdEvent {
  enum Type : uint8_t { end = 0, planar = 1, start = 2 };  // the sweep's order at one position
  static constexpr uint32_t kMaxPrims = uint32_t(1) << 30;  // ids below it fit beside the type
  float pos;
  uint32_t key;  // type << 30 | primitive: the order at one position

  KdEvent() = default;
  KdEvent(float p, uint32_t prim, Type type) : pos(p), key(uint32_t(type) << 30 | prim) {}
  uint32_t prim() const { return key & (kMaxPrims - 1); }
  Type type() const { return Type(key >> 30); }
};

// Position, then type (ends before planars before starts), then primitive: a total order, so
// the lists and the tree are the same on every run.
inline bool operator<(const KdEvent& a, const KdEvent& b) {
  if (a.pos != b.pos) return a.pos < b.pos;
  return a.key < b.key;
}

using KdEventLists = std::array<std::vector<KdEvent>, 3>;

// Appends the events of primitive `id` clipped to `box` (kd_clip.hpp); false (and nothing
// appended) when no part of it is inside.
bool append_events(const PrimitiveSet& prims, uint32_t id, const Box3& box, KdEventLists& out);

// Appends the events of primitive `id` whose clipped bounds are `b`.
void append_bounds_events(const Box3& b, uint32_t id, KdEventLists& out);

// Sorts each list.
void sort_events(KdEventLists& lists);

// Merges the sorted `extra` lists into the sorted `lists`, keeping them sorted.
void merge_events(KdEventLists& lists, KdEventLists&& extra);

}  // namespace cb
