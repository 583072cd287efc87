#include "harness/json_at.hpp"

#include <algorithm>
#include <cmath>

#include "core/error.hpp"

namespace cb {
namespace {

// RFC 6901 escaping of one reference token.
std::string escape_token(const std::string& key) {
  std::string out;
  for (char c : key) {
    if (c == '~') out += "~0";
    else if (c == '/') out += "~1";
    else out += c;
  }
  return out;
}

}  // namespace

const char* json_kind(const nlohmann::json& v) {
  if (v.is_boolean()) return "a boolean";
  if (v.is_number_integer()) return "an integer";
  if (v.is_number()) return "a number";
  if (v.is_string()) return "a string";
  if (v.is_array()) return "an array";
  if (v.is_object()) return "an object";
  return "null";
}

void JsonAt::fail(const std::string& message) const {
  throw InputError(file_ + ": " + path() + ": " + message);
}

bool JsonAt::has(const std::string& key) const {
  return value_->is_object() && value_->contains(key);
}

JsonAt JsonAt::operator[](const std::string& key) const {
  as_object();
  const auto it = value_->find(key);
  if (it == value_->end()) fail("missing key '" + key + "'");
  return JsonAt(*it, file_, path_ + "/" + escape_token(key));
}

JsonAt JsonAt::at(std::size_t i) const {
  return JsonAt((*value_)[i], file_, path_ + "/" + std::to_string(i));
}

void JsonAt::expect_keys(const std::vector<std::string>& allowed,
                         const std::vector<std::string>& required) const {
  as_object();
  for (const auto& [key, v] : value_->items()) {
    if (std::find(allowed.begin(), allowed.end(), key) != allowed.end()) continue;
    std::string known;
    for (const auto& a : allowed) known += (known.empty() ? "" : ", ") + a;
    JsonAt(v, file_, path_ + "/" + escape_token(key)).fail("unknown key (known: " + known + ")");
  }
  for (const auto& r : required)
    if (!value_->contains(r)) fail("missing key '" + r + "'");
}

std::string JsonAt::as_string() const {
  if (!value_->is_string()) fail(std::string("expected a string, got ") + json_kind(*value_));
  return value_->get<std::string>();
}

int64_t JsonAt::as_integer() const {
  // 1e3 is a whole number written as a float: accept it, since sizes are often written so.
  if (value_->is_number_float()) {
    // Range first: converting a double beyond int64_t is undefined (the fuzzer found a
    // resolution of 6.7e114 converted before its range was checked).
    const double d = value_->get<double>();
    if (std::abs(d) < 9e15 && d == std::trunc(d)) return int64_t(d);
  }
  if (!value_->is_number_integer()) fail(std::string("expected an integer, got ") + json_kind(*value_));
  return value_->get<int64_t>();
}

double JsonAt::as_number() const {
  if (!value_->is_number()) fail(std::string("expected a number, got ") + json_kind(*value_));
  return value_->get<double>();
}

bool JsonAt::as_bool() const {
  if (!value_->is_boolean()) fail(std::string("expected a boolean, got ") + json_kind(*value_));
  return value_->get<bool>();
}

std::vector<JsonAt> JsonAt::as_array() const {
  if (!value_->is_array()) fail(std::string("expected an array, got ") + json_kind(*value_));
  std::vector<JsonAt> out;
  for (std::size_t i = 0; i < value_->size(); ++i) out.push_back(at(i));
  return out;
}

std::vector<JsonAt> JsonAt::one_or_many() const {
  if (value_->is_array()) return as_array();
  return {*this};
}

const nlohmann::json& JsonAt::as_object() const {
  if (!value_->is_object()) fail(std::string("expected an object, got ") + json_kind(*value_));
  return *value_;
}

}  // namespace cb
