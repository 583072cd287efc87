// Counters kept per query type: what eye rays cost against shadow rays. The renderer holds one
// Counters per type and hands a query the counters of its type, so strategies and their stats
// policies stay as they are and the timing variant pays nothing. A new query type (cone, beam,
// form factor) is one enum entry, its name and the ray counter that counts it.
#pragma once

#include <array>

#include "core/stats.hpp"

namespace cb {

// Order matters only inside this file; names are what is stable (the `rays` counter's names).
enum class QueryType : uint8_t {
  eye, shadow, reflection, refraction, light_sample, glossy, diffuse, formfactor, cone,
  count_
};

inline constexpr std::size_t kQueryTypeCount = static_cast<std::size_t>(QueryType::count_);

std::string_view query_type_name(QueryType q);
bool query_type_from_name(std::string_view name, QueryType& out);
// The `rays` counter that counts the queries of type `q` (of the same name).
Counter ray_counter(QueryType q);

struct QueryCounters {
  std::array<Counters, kQueryTypeCount> by_type{};

  Counters& operator[](QueryType q) { return by_type[static_cast<std::size_t>(q)]; }
  const Counters& operator[](QueryType q) const { return by_type[static_cast<std::size_t>(q)]; }
  // Counts one query of type `q` in its own counters; returns them for the query's tests.
  Counters& start(QueryType q) {
    Counters& c = (*this)[q];
    ++c[ray_counter(q)];
    return c;
  }
  QueryCounters& operator+=(const QueryCounters& o) {
    for (std::size_t i = 0; i < kQueryTypeCount; ++i) by_type[i] += o.by_type[i];
    return *this;
  }
  bool operator==(const QueryCounters&) const = default;
  Counters total() const;    // the sum over query types
  uint64_t tests() const;    // prim_* + bound_* over every type (the heat map's figure)
};

// {"eye": {"rays": {...}, "tests": {...}}, "shadow": ...}: every type, zeros included.
void to_json(nlohmann::json& j, const QueryCounters& c);
void from_json(const nlohmann::json& j, QueryCounters& c);

}  // namespace cb
