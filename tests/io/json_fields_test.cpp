// Strict JSON member reading: pointer escaping, typed reads with their error paths, and
// finish() rejecting members nothing read.
#include "io/json_fields.hpp"

#include <gtest/gtest.h>

#include <functional>

#include "core/error.hpp"

namespace cb {
namespace {

const std::string kFile = "f.json";

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(JsonFields, PointerSegmentsAreEscaped) {
  EXPECT_EQ(json_pointer_segment("a/b~c"), "a~1b~0c");
  const JsonPlace root{&kFile, ""};
  EXPECT_EQ(root.child("x").child(3).path, "/x/3");
}

TEST(JsonFields, TypedReadsAndUnknownKeys) {
  const auto j = nlohmann::json::parse(R"({"n": 2.5, "v": [1, 2, 3], "i": 4, "b": true, "s": "t", "a/b": 1})");
  const JsonPlace root{&kFile, ""};
  JsonObject o(j, root.child("top"));
  EXPECT_EQ(o.number("n"), 2.5f);
  EXPECT_EQ(o.number("absent", 7.0f), 7.0f);
  EXPECT_EQ(o.vec3("v"), Vec3(1, 2, 3));
  EXPECT_EQ(o.integer("i", 0), 4);
  EXPECT_TRUE(o.boolean("b", false));
  EXPECT_EQ(o.string("s"), "t");
  EXPECT_EQ(error_of([&] { o.finish(); }), "f.json: /top/a~1b: unknown key");
  EXPECT_EQ(error_of([&] { o.number("s"); }), "f.json: /top/s: expected a number");
  EXPECT_EQ(error_of([&] { o.string("missing"); }), "f.json: /top: missing key \"missing\"");
  EXPECT_EQ(error_of([&] { o.integer("n", 0); }), "f.json: /top/n: expected an integer");
  EXPECT_EQ(error_of([&] { JsonObject(nlohmann::json(3), root); }), "f.json: /: expected an object");
}

}  // namespace
}  // namespace cb
