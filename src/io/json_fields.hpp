// Strict reading of JSON objects for the scene (and experiment) files: every value is checked
// for its type and finiteness, every error names the file and the JSON pointer of the value
// ("scene.json: /materials/3/kd: expected a number"), and keys that nothing read are errors.
#pragma once

#include <cstdint>
#include <initializer_list>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/math.hpp"

namespace cb {

// A JSON pointer segment for `key` (with '~' and '/' escaped).
std::string json_pointer_segment(std::string_view key);

// Where a value sits: the file name and the JSON pointer.
struct JsonPlace {
  const std::string* file;
  std::string path;  // "" is the document root

  JsonPlace child(std::string_view key) const { return {file, path + "/" + json_pointer_segment(key)}; }
  JsonPlace child(std::size_t index) const { return {file, path + "/" + std::to_string(index)}; }
  [[noreturn]] void fail(const std::string& message) const;
};

// Typed reads of single values.
float json_float(const nlohmann::json& j, const JsonPlace& at);
Vec3 json_vec3(const nlohmann::json& j, const JsonPlace& at);
int64_t json_integer(const nlohmann::json& j, const JsonPlace& at);
bool json_bool(const nlohmann::json& j, const JsonPlace& at);
std::string json_string(const nlohmann::json& j, const JsonPlace& at);
const nlohmann::json& json_array(const nlohmann::json& j, const JsonPlace& at);

// Reads an object's members by name; finish() rejects any member not read.
class JsonObject {
 public:
  JsonObject(const nlohmann::json& j, JsonPlace at);

  bool has(std::string_view key) const;
  // The member's value (required: fails when absent) and its place.
  const nlohmann::json& get(std::string_view key);
  const nlohmann::json* find(std::string_view key);
  JsonPlace place(std::string_view key) const { return at_.child(key); }
  const JsonPlace& place() const { return at_; }

  float number(std::string_view key, float fallback);
  float number(std::string_view key);
  Vec3 vec3(std::string_view key, Vec3 fallback);
  Vec3 vec3(std::string_view key);
  int64_t integer(std::string_view key, int64_t fallback);
  bool boolean(std::string_view key, bool fallback);
  std::string string(std::string_view key, const std::string& fallback);
  std::string string(std::string_view key);

  void finish() const;

 private:
  const nlohmann::json& j_;
  JsonPlace at_;
  std::vector<std::string_view> used_;
};

}  // namespace cb
