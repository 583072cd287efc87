// `hybrid`: a hierarchy of uniform grids (nested / adaptive grids in the spirit of Jevans &
// Wyvill 1989 and Klimaszewski & Sederberg 1997): a cell holding more than `threshold`
// primitives becomes a grid of its own, and every level is walked by the same 3D-DDA as `grid`.
// Layout: 8 B per cell (leaf: id range; interior: subgrid index), 68 B per grid (its geometry).
#pragma once

#include <vector>

#include "accel/common/cell_assign.hpp"
#include "accel/common/cone_cells.hpp"
#include "accel/common/dda.hpp"
#include "accel/common/leaf_intersect.hpp"
#include "accel/common/mailboxed_strategy.hpp"
#include "accel/registry.hpp"

namespace cb {

struct HybridCell {
  uint32_t begin;  // leaf: first id in the id array; subgrid cell: the grid's index
  uint32_t count;  // leaf: id count; kHybridSub: the cell is a grid of its own
};
inline constexpr uint32_t kHybridSub = 0xffffffffu;

struct HybridGrid {
  GridGeom geom;
  uint32_t first_cell;  // its cells are cells[first_cell .. first_cell + geom.cell_count())
  uint32_t level;       // 0: the top grid
};

class HybridGrids final : public MailboxedStrategy<HybridGrids> {
 public:
  HybridGrids(const PrimitiveSet& prims, const Params& params);

  nlohmann::json info() const override;
  // Most cells one ray can enter over all levels (the loop bounds of the nested walks).
  uint64_t max_cells_on_line() const;

  const PrimitiveSet& primitives() const { return prims_; }
  // The cells the cone may meet on every level: a subgrid cell counted as a node and walked
  // in turn, a leaf cell as a step.
  template <class Stats>
  void cone_candidates(const PreparedCone& cone, std::vector<uint32_t>& ids, Stats& stats) const {
    if constexpr (Stats::counting) stats.add(Counter::bound_box);
    if (!ids_.empty() && cone.overlaps(grids_[0].geom.box)) cone_grid(0, cone, ids, stats);
  }

 private:
  friend class MailboxedStrategy<HybridGrids>;

  template <class Mailbox, class Stats>
  bool closest_with(const PreparedRay& r, Hit& hit, Stats& stats) const {
    float t0, t1;
    if (ids_.empty() || !clip_to_box(grids_[0].geom.box, r, hit.t, t0, t1)) return false;
    Mailbox mb;
    bool found = false;
    auto visit = [&](const HybridCell& c, float t_exit) {
      found |= test_closest(prims_, ids_.data() + c.begin, c.count, r, hit, mb, stats);
      return hit.t <= t_exit;  // accept a hit only once the walk has passed it
    };
    walk(0, r, t0, t1, stats, visit);
    return found;
  }
  template <class Mailbox, class Stats>
  bool any_with(const PreparedRay& r, Stats& stats) const {
    float t0, t1;
    if (ids_.empty() || !clip_to_box(grids_[0].geom.box, r, r.tmax, t0, t1)) return false;
    Mailbox mb;
    auto visit = [&](const HybridCell& c, float) {
      return test_any(prims_, ids_.data() + c.begin, c.count, r, mb, stats);
    };
    return walk(0, r, t0, t1, stats, visit);
  }

  // DDA over grid g on [ts, te]; a subgrid cell is walked on the cell's own interval, whose
  // bounding planes are the parent's planes bit for bit, so the levels agree on every t.
  template <class Stats, class Visit>
  bool walk(uint32_t g, const PreparedRay& r, float ts, float te, Stats& stats,
            Visit& visit) const {
    const HybridGrid& grid = grids_[g];
    return dda_walk(grid.geom, r, ts, te, [&](uint32_t c, float t_enter, float t_exit) {
      const HybridCell& cell = cells_[grid.first_cell + c];
      if (cell.count == kHybridSub) {
        if constexpr (Stats::counting) stats.add(Counter::node);
        return walk(cell.begin, r, t_enter, t_exit, stats, visit);
      }
      count_cell(cell.count, stats);
      return visit(cell, t_exit);
    });
  }

  template <class Stats>
  void cone_grid(uint32_t g, const PreparedCone& cone, std::vector<uint32_t>& ids,
                 Stats& stats) const {
    const HybridGrid& grid = grids_[g];
    for_cone_cells(grid.geom, cone, stats, [&](uint32_t c) {
      const HybridCell& cell = cells_[grid.first_cell + c];
      if (cell.count == kHybridSub) {
        if constexpr (Stats::counting) stats.add(Counter::node);
        cone_grid(cell.begin, cone, ids, stats);
        return;
      }
      count_cell(cell.count, stats);
      ids.insert(ids.end(), ids_.begin() + cell.begin, ids_.begin() + cell.begin + cell.count);
    });
  }

  const PrimitiveSet& prims_;
  nlohmann::json params_;
  bool clamped_ = false;
  float pad_ = 0.0f;
  double build_ms_ = 0.0;
  std::vector<HybridGrid> grids_;
  std::vector<HybridCell> cells_;
  std::vector<uint32_t> ids_;
};

StrategyEntry hybrid_entry();

}  // namespace cb
