#include "harness/cell_visitor.hpp"

#include <map>

#include "core/error.hpp"

namespace cb {

void visit_cells(const Experiment& e, const CellPlan& plan, const std::vector<Cell>& cells,
                 const CellVisit& visit, const SceneHooks& hooks) {
  std::size_t i = 0;
  while (i < cells.size()) {
    const std::size_t scene = cells[i].scene;
    std::size_t end = i;
    while (end < cells.size() && cells[end].scene == scene) ++end;
    const SceneSpec& spec = e.scenes[plan.scenes[scene].spec];
    std::unique_ptr<SceneWork> work;
    if (spec.skip_reason.empty())
      work = prepare_scene(e, plan.scenes[scene]);
    // Cells are strategy-major within a scene, so without hold_builds one built strategy is
    // live at a time; with it every variant stays built until scene_done has run.
    struct Build {
      std::unique_ptr<BuiltStrategy> built;
      std::string failure;
    };
    std::map<std::pair<std::size_t, std::size_t>, Build> builds;
    for (; i < end; ++i) {
      const Cell& cell = cells[i];
      nlohmann::json record = cell_identity(e, plan, cell, work.get());
      std::string reason = work ? budget_skip_reason(e, cell, *work) : spec.skip_reason;
      if (reason.empty()) {
        const std::pair key{cell.strategy, cell.variant};
        if (!builds.count(key)) {
          if (!hooks.hold_builds) builds.clear();
          Build& b = builds[key];
          // Parameters were validated before any work, so a build that throws here stopped at
          // one of the strategy's resource caps on this scene: the sweep records it and goes on.
          try {
            b.built = std::make_unique<BuiltStrategy>(build_cell_strategy(e, cell, *work->prims));
          } catch (const InputError& err) {
            b.failure = std::string("build stopped: ") + err.what();
          } catch (const UsageError& err) {
            b.failure = std::string("build stopped: ") + err.what();
          }
        }
        reason = builds[key].failure;
      }
      if (!reason.empty()) {
        record["status"] = "skipped";
        record["reason"] = reason;
        visit(cell, record, nullptr, nullptr);
        continue;
      }
      const BuiltStrategy* built = builds.at({cell.strategy, cell.variant}).built.get();
      record["status"] = "ok";
      record["build_ms"] = built->build_ms;
      // null when the strategy cannot tell (Embree keeps its memory to itself).
      const auto bytes = built->info.find("bytes");
      record["bytes"] = bytes != built->info.end() && bytes->is_number() ? *bytes : nlohmann::json();
      record["info"] = built->info;
      visit(cell, record, work.get(), built);
    }
    if (hooks.scene_done) hooks.scene_done();
  }
}

}  // namespace cb
