// The stats of one render: the stable JSON of `render --stats` (rays.*, tests.*, time.*,
// threads, accel, image) and the short summary printed after a render.
#pragma once

#include <ostream>
#include <string>

#include <nlohmann/json.hpp>

#include "core/stats.hpp"

namespace cb {

struct RunStats {
  std::string scene, accel;
  nlohmann::json params, strategy_info;
  double input_ms = 0, build_ms = 0, render_ms = 0;
  int threads = 0, width = 0, height = 0, max_depth = 0;
  float cutoff = 0;
  bool spd = false, counting = true;
  Counters counters;
  uint64_t nonfinite = 0;
};

nlohmann::json to_json(const RunStats& s);
void print_summary(std::ostream& out, const RunStats& s);

}  // namespace cb
