// Reading a JSON document with its place attached: every value knows its file and JSON path
// (RFC 6901, "/strategies/2/params/leaf_size"), so a wrong type, a missing or an unknown key is
// one InputError line naming both — the validation of experiment and golden files.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace cb {

class JsonAt {
 public:
  JsonAt(const nlohmann::json& value, std::string file, std::string path = "")
      : value_(&value), file_(std::move(file)), path_(std::move(path)) {}

  const nlohmann::json& json() const { return *value_; }
  const std::string& file() const { return file_; }
  std::string path() const { return path_.empty() ? "/" : path_; }

  // Throws InputError "file: /path: message".
  [[noreturn]] void fail(const std::string& message) const;

  bool has(const std::string& key) const;
  JsonAt operator[](const std::string& key) const;  // required key; fails when absent
  JsonAt at(std::size_t i) const;

  // The value must be an object with no key outside `allowed` and every key in `required`.
  void expect_keys(const std::vector<std::string>& allowed,
                   const std::vector<std::string>& required = {}) const;

  std::string as_string() const;
  int64_t as_integer() const;
  double as_number() const;
  bool as_bool() const;
  std::vector<JsonAt> as_array() const;
  // An array's elements, or the value itself as a one-element list.
  std::vector<JsonAt> one_or_many() const;
  const nlohmann::json& as_object() const;

 private:
  const nlohmann::json* value_;
  std::string file_;
  std::string path_;
};

// "an integer", "a string", ...: the JSON kind of `v`, as error messages name it.
const char* json_kind(const nlohmann::json& v);

}  // namespace cb
