#include "core/stats.hpp"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <set>

namespace cb {
namespace {

TEST(Stats, EveryCounterHasAUniqueNameThatRoundTrips) {
  std::set<std::string_view> seen;
  for (std::size_t i = 0; i < kCounterCount; ++i) {
    const CounterName n = counter_name(Counter(i));
    EXPECT_TRUE(seen.insert(n.name).second) << n.name;
    Counter back;
    ASSERT_TRUE(counter_from_name(n.name, back));
    EXPECT_EQ(std::size_t(back), i);
  }
}

TEST(Stats, JsonRoundTripAndDerivedBound) {
  Counters c;
  c[Counter::eye] = 3;
  c[Counter::bound_box] = 5;
  c[Counter::bound_sphere] = 2;
  const nlohmann::json j = c;
  EXPECT_EQ(j["rays"]["eye"], 3);
  EXPECT_EQ(j["tests"]["bound"], 7);
  EXPECT_EQ(j.get<Counters>(), c);
}


}  // namespace
}  // namespace cb
