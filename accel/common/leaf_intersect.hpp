// Testing the primitives of one cell or leaf, with the mailbox policy, for closest and any hit,
// and the two queries of a tree that visits its leaves front to back. Shared by grid, octree,
// hybrid and kd-tree so their counts mean the same thing.
#pragma once

#include <cstdint>

#include "scene/primitive_set.hpp"

namespace cb {

template <class Mailbox, class Stats>
inline bool test_closest(const PrimitiveSet& prims, const uint32_t* ids, uint32_t count,
                         const PreparedRay& r, Hit& best, Mailbox& mb, Stats& stats) {
  bool found = false;
  for (uint32_t k = 0; k < count; ++k) {
    const uint32_t id = ids[k];
    if (mb.seen(id)) {
      if constexpr (Stats::counting) stats.add(Counter::mailbox_skip);
      continue;
    }
    found |= prims.intersect(id, r, best, stats);
  }
  return found;
}

template <class Mailbox, class Stats>
inline bool test_any(const PrimitiveSet& prims, const uint32_t* ids, uint32_t count,
                     const PreparedRay& r, Mailbox& mb, Stats& stats) {
  for (uint32_t k = 0; k < count; ++k) {
    const uint32_t id = ids[k];
    if (mb.seen(id)) {
      if constexpr (Stats::counting) stats.add(Counter::mailbox_skip);
      continue;
    }
    if (prims.occludes(id, r, stats)) return true;
  }
  return false;
}

// One grid cell entered, holding `count` primitives: a cell is a grid's leaf, so an empty one
// counts as an empty leaf too (Havran's N_EL), beside the step.
template <class Stats>
inline void count_cell(uint32_t count, Stats& stats) {
  if constexpr (Stats::counting) {
    stats.add(Counter::cell_step);
    if (count == 0) stats.add(Counter::empty_leaf);
  }
}

// One visit of a leaf holding `count` primitives.
template <class Stats>
inline void count_leaf(uint32_t count, Stats& stats) {
  if constexpr (Stats::counting) {
    stats.add(Counter::leaf);
    if (count == 0) stats.add(Counter::empty_leaf);
  }
}

// The closest hit over a tree's leaves (anything with `begin` and `count` into `ids`), where
// walk(tmax, visit) visits them front to back along the ray, calling visit(leaf, t_exit) and
// stopping when it returns true.
template <class Mailbox, class Stats, class Walk>
inline bool closest_in_leaves(const PrimitiveSet& prims, const uint32_t* ids, const PreparedRay& r,
                              Hit& hit, Stats& stats, Walk&& walk) {
  Mailbox mb;
  bool found = false;
  walk(hit.t, [&](const auto& leaf, float t_exit) {
    count_leaf(leaf.count, stats);
    found |= test_closest(prims, ids + leaf.begin, leaf.count, r, hit, mb, stats);
    // A primitive of this leaf may be hit beyond it, where a later leaf may hold a nearer
    // one: the hit is kept as a bound and accepted once the walk has passed it.
    return hit.t <= t_exit;
  });
  return found;
}

// Whether anything blocks the ray, over the same walk.
template <class Mailbox, class Stats, class Walk>
inline bool any_in_leaves(const PrimitiveSet& prims, const uint32_t* ids, const PreparedRay& r,
                          Stats& stats, Walk&& walk) {
  Mailbox mb;
  return walk(r.tmax, [&](const auto& leaf, float) {
    count_leaf(leaf.count, stats);
    return test_any(prims, ids + leaf.begin, leaf.count, r, mb, stats);
  });
}

}  // namespace cb
