#include "core/stats.hpp"

#include <nlohmann/json.hpp>

namespace cb {
namespace {

constexpr std::array<CounterName, kCounterCount> kNames = {{
    {"rays", "eye"},          {"rays", "eye_hit"},       {"rays", "shadow"},
    {"rays", "reflection"},   {"rays", "refraction"},    {"rays", "light_sample"},
    {"rays", "glossy"},       {"rays", "diffuse"},       {"rays", "shadow_segment"},
    {"rays", "formfactor"},   {"rays", "cone"},
    {"tests", "bound_box"},
    {"tests", "bound_sphere"}, {"tests", "node"},         {"tests", "leaf"},
    {"tests", "empty_leaf"},  {"tests", "cell_step"},    {"tests", "prim_sphere"},
    {"tests", "prim_polygon"}, {"tests", "prim_triangle"}, {"tests", "prim_cone"},
    {"tests", "hit_sphere"},  {"tests", "hit_polygon"},  {"tests", "hit_triangle"},
    {"tests", "hit_cone"},    {"tests", "mailbox_skip"}, {"tests", "fragment"},
    {"tests", "fallback"},
}};

}  // namespace

CounterName counter_name(Counter c) { return kNames[static_cast<std::size_t>(c)]; }

bool counter_from_name(std::string_view name, Counter& out) {
  for (std::size_t i = 0; i < kCounterCount; ++i) {
    if (kNames[i].name == name) {
      out = static_cast<Counter>(i);
      return true;
    }
  }
  return false;
}

uint64_t Counters::prim_tests() const {
  return (*this)[Counter::prim_sphere] + (*this)[Counter::prim_polygon] +
         (*this)[Counter::prim_triangle] + (*this)[Counter::prim_cone];
}

uint64_t Counters::bound_tests() const {
  return (*this)[Counter::bound_box] + (*this)[Counter::bound_sphere];
}

uint64_t Counters::rays() const {
  uint64_t n = 0;
  for (std::size_t i = 0; i < kCounterCount; ++i)
    if (kNames[i].group == "rays" && kNames[i].name != "eye_hit") n += value[i];
  return n;
}

void to_json(nlohmann::json& j, const Counters& c) {
  j = nlohmann::json::object();
  j["rays"] = nlohmann::json::object();
  j["tests"] = nlohmann::json::object();
  for (std::size_t i = 0; i < kCounterCount; ++i)
    j[std::string(kNames[i].group)][std::string(kNames[i].name)] = c.value[i];
  j["tests"]["bound"] = c.bound_tests();
}

void from_json(const nlohmann::json& j, Counters& c) {
  c = Counters{};
  for (std::size_t i = 0; i < kCounterCount; ++i) {
    const auto group = j.find(std::string(kNames[i].group));
    if (group == j.end()) continue;
    const auto v = group->find(std::string(kNames[i].name));
    if (v != group->end()) c.value[i] = v->get<uint64_t>();
  }
}

}  // namespace cb
