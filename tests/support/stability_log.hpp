// What the stability suite measured, case by case and strategy by strategy: rays tried,
// failures and the worst error, kept for the Markdown report that the suite writes when
// CB_STABILITY_REPORT names a file (tests/stability/report_test.cpp, docs in results/).
#pragma once

#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <map>
#include <string>
#include <utility>

namespace cb::test {

// One case × strategy cell. `fail` keeps the first failure's description for the gtest message.
struct Tally {
  uint64_t rays = 0, failures = 0;
  double worst_error = 0.0;
  std::string first_failure;
  // The resource cap (e.g. "max_refs") at which the strategy refused the scene with its
  // documented error: neither a pass nor a failure, and the report says so.
  std::string declined;
  void fail(const std::string& what) {
    if (failures++ == 0) first_failure = what;
  }
  void error(double e) { worst_error = std::max(worst_error, e); }
  void merge(const Tally& o) {
    if (failures == 0 && o.failures > 0) first_failure = o.first_failure;
    rays += o.rays, failures += o.failures, worst_error = std::max(worst_error, o.worst_error);
    if (!o.declined.empty()) declined = o.declined;
  }
};

struct StabilityCell {
  Tally tally;
  bool exact = true;  // false: Embree, reported but not required to be exact
  std::string note;
};

// The test binary's one collector (function-local, filled by the tests, read at exit).
class StabilityLog {
 public:
  void add(const std::string& case_name, const std::string& strategy, const Tally& t, bool exact,
           const std::string& note = "") {
    StabilityCell& c = cells_[{case_name, strategy}];
    c.tally.merge(t);
    c.exact = exact;
    if (!note.empty()) c.note = note;
  }
  const std::map<std::pair<std::string, std::string>, StabilityCell>& cells() const {
    return cells_;
  }

 private:
  std::map<std::pair<std::string, std::string>, StabilityCell> cells_;
};

// Primitives in the extreme crowd scenes: CB_STABILITY_CROWD (default `n`; 10^6 makes a
// report that takes minutes over every strategy variant).
inline uint32_t crowd_size(uint32_t n) {
  const char* s = std::getenv("CB_STABILITY_CROWD");
  const long k = s ? std::atol(s) : 0;
  return k > 0 ? uint32_t(k) : n;
}

inline StabilityLog& stability_log() {
  static StabilityLog log;
  return log;
}

// Scales a case's ray count by CB_STABILITY_SCALE (default 1; the report uses larger ones).
inline uint64_t scaled_rays(uint64_t n) {
  const char* s = std::getenv("CB_STABILITY_SCALE");
  const double k = s ? std::atof(s) : 1.0;
  return k > 0.0 ? uint64_t(double(n) * k) : n;
}

}  // namespace cb::test
