// The registry: every strategy by name, with a one-line description and its parameters; builds
// a strategy from a name and a JSON parameter object. An unknown name or parameter is an error.
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "accel/params.hpp"
#include "accel/strategy.hpp"

namespace cb {

struct StrategyEntry {
  std::string name;
  std::string description;
  std::vector<ParamSpec> params;
  std::function<std::unique_ptr<Strategy>(const PrimitiveSet&, const Params&)> build;
  // Exact strategies return brute force's closest hit (id and t, bit for bit) and occlusion
  // answer; the harness fails a sweep where one does not. Only a time reference may be inexact.
  bool exact = true;
  // Names it no longer takes, each with where it went (an error that says the new name).
  std::vector<RetiredParam> retired = {};
  // Figures of the built structure too costly for every build (the end-point overlap), made
  // from a build of their own, outside any timed one; empty where the strategy has none.
  std::function<nlohmann::json(const PrimitiveSet&, const Params&)> quality = {};
};

const std::vector<StrategyEntry>& strategy_registry();
const StrategyEntry& find_strategy(const std::string& name);  // throws UsageError
// The entry's parameters from a user's object (throws UsageError on a mismatch).
Params params_of(const StrategyEntry& e, const nlohmann::json& given);

// Builds the named strategy; the PrimitiveSet must outlive it.
std::unique_ptr<Strategy> make_strategy(const std::string& name, const nlohmann::json& params,
                                        const PrimitiveSet& prims);

nlohmann::json registry_json();

}  // namespace cb
