// Typed, path-reporting reads of nlohmann::json values; the one place that decides what counts
// as a number, an integer or a vector in cullbench's JSON files.
#include "io/json_fields.hpp"

#include <algorithm>
#include <cmath>

#include "core/error.hpp"

namespace cb {

std::string json_pointer_segment(std::string_view key) {
  std::string s;
  for (char c : key) {
    if (c == '~') s += "~0";
    else if (c == '/') s += "~1";
    else s += c;
  }
  return s;
}

void JsonPlace::fail(const std::string& message) const {
  throw InputError(*file + ": " + (path.empty() ? std::string("/") : path) + ": " + message);
}

float json_float(const nlohmann::json& j, const JsonPlace& at) {
  if (!j.is_number()) at.fail("expected a number");
  const double d = j.get<double>();
  const float f = float(d);
  if (!std::isfinite(d)) at.fail("expected a finite number");
  if (!std::isfinite(f)) at.fail("number out of float range");
  return f;
}

Vec3 json_vec3(const nlohmann::json& j, const JsonPlace& at) {
  if (!j.is_array() || j.size() != 3) at.fail("expected an array of 3 numbers");
  return Vec3(json_float(j[0], at.child(0)), json_float(j[1], at.child(1)),
              json_float(j[2], at.child(2)));
}

int64_t json_integer(const nlohmann::json& j, const JsonPlace& at) {
  if (j.is_number_integer()) return j.get<int64_t>();
  if (j.is_number_float()) {
    const double d = j.get<double>();
    if (std::isfinite(d) && d == std::floor(d) && std::fabs(d) < 9e15) return int64_t(d);
  }
  at.fail("expected an integer");
}

bool json_bool(const nlohmann::json& j, const JsonPlace& at) {
  if (!j.is_boolean()) at.fail("expected true or false");
  return j.get<bool>();
}

std::string json_string(const nlohmann::json& j, const JsonPlace& at) {
  if (!j.is_string()) at.fail("expected a string");
  return j.get<std::string>();
}

const nlohmann::json& json_array(const nlohmann::json& j, const JsonPlace& at) {
  if (!j.is_array()) at.fail("expected an array");
  return j;
}

JsonObject::JsonObject(const nlohmann::json& j, JsonPlace at) : j_(j), at_(std::move(at)) {
  if (!j_.is_object()) at_.fail("expected an object");
}

bool JsonObject::has(std::string_view key) const { return j_.contains(key); }

const nlohmann::json* JsonObject::find(std::string_view key) {
  const auto it = j_.find(key);
  if (it == j_.end()) return nullptr;
  used_.push_back(key);
  return &*it;
}

const nlohmann::json& JsonObject::get(std::string_view key) {
  const nlohmann::json* v = find(key);
  if (v == nullptr) at_.fail("missing key \"" + std::string(key) + "\"");
  return *v;
}

float JsonObject::number(std::string_view key, float fallback) {
  const nlohmann::json* v = find(key);
  return v ? json_float(*v, place(key)) : fallback;
}
float JsonObject::number(std::string_view key) { return json_float(get(key), place(key)); }

Vec3 JsonObject::vec3(std::string_view key, Vec3 fallback) {
  const nlohmann::json* v = find(key);
  return v ? json_vec3(*v, place(key)) : fallback;
}
Vec3 JsonObject::vec3(std::string_view key) { return json_vec3(get(key), place(key)); }

int64_t JsonObject::integer(std::string_view key, int64_t fallback) {
  const nlohmann::json* v = find(key);
  return v ? json_integer(*v, place(key)) : fallback;
}

bool JsonObject::boolean(std::string_view key, bool fallback) {
  const nlohmann::json* v = find(key);
  return v ? json_bool(*v, place(key)) : fallback;
}

std::string JsonObject::string(std::string_view key, const std::string& fallback) {
  const nlohmann::json* v = find(key);
  return v ? json_string(*v, place(key)) : fallback;
}
std::string JsonObject::string(std::string_view key) { return json_string(get(key), place(key)); }

void JsonObject::finish() const {
  for (const auto& [key, value] : j_.items())
    if (std::find(used_.begin(), used_.end(), std::string_view(key)) == used_.end())
      at_.child(key).fail("unknown key");
}

}  // namespace cb
