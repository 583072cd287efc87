// `grid`: the SEADS uniform grid (Fujimoto et al. 1986) traversed by 3D-DDA (Amanatides & Woo
// 1987). Compact layout: one offsets array (4 B per cell) and one primitive-id array (4 B per
// reference). A hit is accepted only once the walk has passed its t.
#pragma once

#include <vector>

#include "accel/common/cell_assign.hpp"
#include "accel/common/cone_cells.hpp"
#include "accel/common/dda.hpp"
#include "accel/common/leaf_intersect.hpp"
#include "accel/common/mailboxed_strategy.hpp"
#include "accel/registry.hpp"

namespace cb {

class UniformGrid final : public MailboxedStrategy<UniformGrid> {
 public:
  UniformGrid(const PrimitiveSet& prims, const Params& params);

  nlohmann::json info() const override;
  const GridGeom& geometry() const { return geom_; }

  const PrimitiveSet& primitives() const { return prims_; }
  // The cells the cone may meet, each counted as a step (and an empty leaf when empty).
  template <class Stats>
  void cone_candidates(const PreparedCone& cone, std::vector<uint32_t>& ids, Stats& stats) const {
    if constexpr (Stats::counting) stats.add(Counter::bound_box);
    if (lists_.ids.empty() || !cone.overlaps(geom_.box)) return;
    for_cone_cells(geom_, cone, stats, [&](uint32_t c) {
      const uint32_t b = lists_.offsets[c], e = lists_.offsets[c + 1];
      count_cell(e - b, stats);
      ids.insert(ids.end(), lists_.ids.begin() + b, lists_.ids.begin() + e);
    });
  }

 private:
  friend class MailboxedStrategy<UniformGrid>;

  template <class Mailbox, class Stats>
  bool closest_with(const PreparedRay& r, Hit& hit, Stats& stats) const {
    float t0, t1;
    if (lists_.ids.empty() || !clip_to_box(geom_.box, r, hit.t, t0, t1)) return false;
    Mailbox mb;
    bool found = false;
    dda_walk(geom_, r, t0, t1, [&](uint32_t c, float, float t_exit) {
      const uint32_t b = lists_.offsets[c], e = lists_.offsets[c + 1];
      count_cell(e - b, stats);
      found |= test_closest(prims_, lists_.ids.data() + b, e - b, r, hit, mb, stats);
      return hit.t <= t_exit;  // a hit beyond this cell may still lose to a later cell's
    });
    return found;
  }
  template <class Mailbox, class Stats>
  bool any_with(const PreparedRay& r, Stats& stats) const {
    float t0, t1;
    if (lists_.ids.empty() || !clip_to_box(geom_.box, r, r.tmax, t0, t1)) return false;
    Mailbox mb;
    return dda_walk(geom_, r, t0, t1, [&](uint32_t c, float, float) {
      const uint32_t b = lists_.offsets[c], e = lists_.offsets[c + 1];
      count_cell(e - b, stats);
      return test_any(prims_, lists_.ids.data() + b, e - b, r, mb, stats);
    });
  }

  const PrimitiveSet& prims_;
  nlohmann::json params_;
  bool clamped_ = false;
  float pad_ = 0.0f;
  double build_ms_ = 0.0;
  GridGeom geom_;
  CellLists lists_;
};

StrategyEntry grid_entry();

}  // namespace cb
