#include "core/query_counters.hpp"

#include <nlohmann/json.hpp>

namespace cb {
namespace {

constexpr std::array<Counter, kQueryTypeCount> kRayCounters = {
    Counter::eye,          Counter::shadow, Counter::reflection, Counter::refraction,
    Counter::light_sample, Counter::glossy, Counter::diffuse, Counter::formfactor,
    Counter::cone,
};

}  // namespace

Counter ray_counter(QueryType q) { return kRayCounters[static_cast<std::size_t>(q)]; }

std::string_view query_type_name(QueryType q) { return counter_name(ray_counter(q)).name; }

bool query_type_from_name(std::string_view name, QueryType& out) {
  for (std::size_t i = 0; i < kQueryTypeCount; ++i)
    if (query_type_name(QueryType(i)) == name) {
      out = QueryType(i);
      return true;
    }
  return false;
}

Counters QueryCounters::total() const {
  Counters sum;
  for (const Counters& c : by_type) sum += c;
  return sum;
}

uint64_t QueryCounters::tests() const {
  uint64_t n = 0;
  for (const Counters& c : by_type) n += c.prim_tests() + c.bound_tests();
  return n;
}

void to_json(nlohmann::json& j, const QueryCounters& c) {
  j = nlohmann::json::object();
  for (std::size_t i = 0; i < kQueryTypeCount; ++i)
    j[std::string(query_type_name(QueryType(i)))] = c.by_type[i];
}

void from_json(const nlohmann::json& j, QueryCounters& c) {
  c = QueryCounters{};
  for (std::size_t i = 0; i < kQueryTypeCount; ++i) {
    const auto it = j.find(std::string(query_type_name(QueryType(i))));
    if (it != j.end()) c.by_type[i] = it->get<Counters>();
  }
}

}  // namespace cb
