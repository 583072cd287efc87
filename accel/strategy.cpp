#include "accel/strategy.hpp"

#include <string>

namespace cb {

namespace {

[[noreturn]] void no_cone_walk(const Strategy& s) {
  const nlohmann::json info = s.info();
  const std::string name = info.contains("name") ? info["name"].get<std::string>() : "this strategy";
  throw UsageError("strategy '" + name + "' does not answer cone queries");
}

}  // namespace

void Strategy::cone(const ConeQuery&, std::vector<ConeFragment>&) const { no_cone_walk(*this); }
void Strategy::cone(const ConeQuery&, std::vector<ConeFragment>&, Counters&) const {
  no_cone_walk(*this);
}

}  // namespace cb
