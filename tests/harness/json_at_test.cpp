// JsonAt: paths in errors, RFC 6901 escaping, kinds.
#include "harness/json_at.hpp"

#include <gtest/gtest.h>

#include "core/error.hpp"

namespace cb {
namespace {

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(JsonAt, ErrorsNameFileAndPath) {
  const nlohmann::json doc = {{"a", {{"b/c", {1, "x"}}}}};
  const JsonAt root(doc, "f.json");
  EXPECT_EQ(error_of([&] { root["a"]["b/c"].at(1).as_integer(); }), "f.json: /a/b~1c/1: expected an integer, got a string");
  EXPECT_EQ(error_of([&] { root["z"]; }), "f.json: /: missing key 'z'");
  EXPECT_EQ(error_of([&] { root.expect_keys({"b"}); }), "f.json: /a: unknown key (known: b)");
  EXPECT_EQ(root["a"]["b/c"].at(0).as_integer(), 1);
  EXPECT_EQ(root["a"]["b/c"].one_or_many().size(), 2u);
  EXPECT_EQ(root["a"]["b/c"].at(0).one_or_many().size(), 1u);
}

TEST(JsonAt, WholeFloatsAreIntegers) {
  const nlohmann::json doc = {1e3, 2.5};
  const JsonAt root(doc, "f.json");
  EXPECT_EQ(root.at(0).as_integer(), 1000);
  EXPECT_THROW(root.at(1).as_integer(), InputError);
}

// Fuzz-found (experiment target): a whole float beyond int64_t, here a workload resolution
// written as 6666...668 (115 digits), was converted to int64_t before its range was checked
// (undefined behaviour, UBSan abort); it must be refused with the path named.
TEST(JsonAt, WholeFloatsBeyondInt64AreRefusedNotConverted) {
  const nlohmann::json doc = nlohmann::json::parse(
      "[" + std::string(114, '6') + "8, -1e300, 9.2233720368547758e18, 1e15]");
  const JsonAt root(doc, "f.json");
  EXPECT_EQ(error_of([&] { root.at(0).as_integer(); }),
            "f.json: /0: expected an integer, got a number");
  EXPECT_THROW(root.at(1).as_integer(), InputError);
  EXPECT_THROW(root.at(2).as_integer(), InputError);
  EXPECT_EQ(root.at(3).as_integer(), int64_t(1e15));
}

}  // namespace
}  // namespace cb
