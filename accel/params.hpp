// Strategy parameters: each strategy declares its parameters with defaults and a description;
// a user's JSON object is checked against them (unknown names and wrong types are errors that
// name the parameter) and completed with the defaults.
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace cb {

struct ParamSpec {
  std::string name;
  nlohmann::json default_value;  // its JSON type is the parameter's type
  std::string description;
  std::vector<nlohmann::json> choices = {};  // non-empty: the value must be one of these
};

class Params {
 public:
  // Throws UsageError naming `strategy` and the parameter on any mismatch.
  Params(const std::string& strategy, const std::vector<ParamSpec>& specs,
         const nlohmann::json& given);

  const nlohmann::json& json() const { return values_; }  // every parameter, defaults filled
  template <class T>
  T get(const std::string& name) const {
    return values_.at(name).get<T>();
  }

 private:
  nlohmann::json values_;
};

// Parses "k=v" (v as JSON, or as a bare string when it is not valid JSON) into `into`.
void parse_param_assignment(const std::string& text, nlohmann::json& into);

}  // namespace cb
