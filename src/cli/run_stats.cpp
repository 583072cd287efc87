#include "run_stats.hpp"

#include <iomanip>

namespace cb {

nlohmann::json to_json(const RunStats& s) {
  nlohmann::json j = s.counters;  // {"rays": {...}, "tests": {...}}
  if (!s.counting) j.erase("tests");  // not counted: absent rather than zero
  j["scene"] = s.scene;
  j["time"] = {{"input_ms", s.input_ms}, {"build_ms", s.build_ms}, {"render_ms", s.render_ms}};
  j["threads"] = s.threads;
  j["accel"] = {{"name", s.accel}, {"params", s.params}, {"info", s.strategy_info}};
  j["image"] = {{"width", s.width}, {"height", s.height}};
  j["settings"] = {{"spd", s.spd}, {"max_depth", s.max_depth}, {"cutoff", s.cutoff},
                   {"counting", s.counting}};
  j["nonfinite_samples"] = s.nonfinite;
  return j;
}

void print_summary(std::ostream& out, const RunStats& s) {
  const Counters& c = s.counters;
  out << s.scene << ": " << s.width << "x" << s.height << (s.spd ? " (SPD mode)" : "") << ", "
      << s.accel << ", " << s.threads << " thread(s)\n";
  out << "  rays   eye " << c[Counter::eye] << " (hit " << c[Counter::eye_hit] << ")  shadow "
      << c[Counter::shadow] << "  reflection " << c[Counter::reflection] << "  refraction "
      << c[Counter::refraction] << "\n";
  if (s.counting) {
    const double rays = double(std::max<uint64_t>(c.rays(), 1));
    out << std::fixed << std::setprecision(2) << "  tests  bound " << c.bound_tests()
        << "  node " << c[Counter::node] << "  leaf " << c[Counter::leaf] << "  cell_step "
        << c[Counter::cell_step] << "  prim " << c.prim_tests() << " (" << c.prim_tests() / rays
        << " per ray)\n";
  }
  out << std::setprecision(1) << "  time   input " << s.input_ms << " ms  build " << s.build_ms
      << " ms  render " << s.render_ms << " ms\n";
  out.unsetf(std::ios::floatfield);
}

}  // namespace cb
