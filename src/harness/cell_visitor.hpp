// The loop `sweep` and `check` share: visit cells in order, scene by scene, loading each scene
// and its ray sets once and building each strategy variant once; cells that cannot run (scene
// unavailable, over budget) are visited with status "skipped" and a reason, never dropped.
#pragma once

#include <functional>
#include <vector>

#include "harness/cells.hpp"
#include "harness/scene_work.hpp"

namespace cb {

// `record` holds the cell's identity and, for a skipped cell, "status": "skipped" and
// "reason"; `work` and `built` are null then. For a runnable cell "status" is "ok".
using CellVisit = std::function<void(const Cell& cell, nlohmann::json& record, const SceneWork* work,
                                     const BuiltStrategy* built)>;

// What interleaved timing needs beyond the per-cell visit: every strategy variant of a scene
// kept built until the scene is done, and a call at that point (work and builds still live).
struct SceneHooks {
  bool hold_builds = false;  // false: one built strategy live at a time (cells are strategy-major)
  std::function<void()> scene_done;
};

void visit_cells(const Experiment& e, const CellPlan& plan, const std::vector<Cell>& cells,
                 const CellVisit& visit, const SceneHooks& hooks = {});

}  // namespace cb
