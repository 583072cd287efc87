// The cells of an experiment: scene × size × strategy × parameters × workload × threads, in a
// fixed order (scene-major, so one scene is in memory at a time) with stable names such as
// "balls-2/bvh:builder=median,leaf_size=2/eye-64x64/t1" that --filter matches and the journal,
// CSV and golden files key on.
#pragma once

#include <string>
#include <vector>

#include "harness/experiment.hpp"

namespace cb {

struct SceneInstance {
  std::size_t spec = 0;  // index into Experiment::scenes
  double size = 0;
  std::string name;  // "balls-2" (generator + size) or the file label
};

struct Cell {
  std::size_t index = 0;  // position in the full expansion
  std::string name;
  std::size_t scene = 0;  // index into CellPlan::scenes
  std::size_t strategy = 0, variant = 0, workload = 0;
  int threads = 1;
  std::string variant_text;  // "builder=median,leaf_size=2"; "" for the defaults
};

struct CellPlan {
  std::vector<SceneInstance> scenes;
  std::vector<Cell> cells;
};

// Throws InputError naming the experiment file when two cells would share a name.
CellPlan expand_cells(const Experiment& e);

// The cells whose names match `regex` (std::regex_search, ECMAScript); "" keeps all.
// UsageError on a malformed expression.
std::vector<Cell> filter_cells(const std::vector<Cell>& cells, const std::string& regex);

std::string variant_text(const nlohmann::json& params);
std::string size_text(double size);

}  // namespace cb
