#include "simulate/json_fields.h"

#include <cmath>
#include <sstream>

namespace wtex::sim::json_fields {
namespace {

std::string list(const std::vector<std::string>& items) {
  std::string out;
  for (size_t i = 0; i < items.size(); ++i) out += (i ? ", " : "") + items[i];
  return out;
}

std::string type_name(const nlohmann::json& j) { return j.type_name(); }

std::string format_number(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

}  // namespace

std::string join(const std::string& path, const std::string& key) { return path.empty() ? key : path + "." + key; }
std::string index(const std::string& path, size_t i) { return path + "[" + std::to_string(i) + "]"; }

void fail(const std::string& path, const std::string& problem) { throw FieldError(path + ": " + problem); }

void check_object(const nlohmann::json& j, const std::string& path, std::initializer_list<const char*> allowed) {
  if (!j.is_object()) fail(path.empty() ? "(top level)" : path, "expected an object, got " + type_name(j));
  for (auto it = j.begin(); it != j.end(); ++it) {
    bool known = false;
    for (const char* a : allowed) known = known || it.key() == a;
    if (!known) {
      std::vector<std::string> names(allowed.begin(), allowed.end());
      fail(join(path, it.key()), "unknown key '" + it.key() + "' (expected one of: " + list(names) + ")");
    }
  }
}

bool has(const nlohmann::json& obj, const char* key) { return obj.is_object() && obj.contains(key); }

const nlohmann::json& require(const nlohmann::json& obj, const char* key, const std::string& path) {
  if (!has(obj, key)) fail(join(path, key), "missing required field");
  return obj.at(key);
}

double number(const nlohmann::json& obj, const char* key, const std::string& path, std::optional<double> fallback,
              double lo, double hi) {
  const std::string p = join(path, key);
  if (!has(obj, key)) {
    if (!fallback) fail(p, "missing required field");
    return *fallback;
  }
  const auto& v = obj.at(key);
  if (!v.is_number()) fail(p, "expected a number, got " + type_name(v));
  const double d = v.get<double>();
  if (!std::isfinite(d)) fail(p, "not a finite number");
  if (d < lo || d > hi)
    fail(p, "value " + format_number(d) + " out of range [" + format_number(lo) + ", " + format_number(hi) + "]");
  return d;
}

int integer(const nlohmann::json& obj, const char* key, const std::string& path, std::optional<int> fallback, int lo,
            int hi) {
  const std::string p = join(path, key);
  if (!has(obj, key)) {
    if (!fallback) fail(p, "missing required field");
    return *fallback;
  }
  const auto& v = obj.at(key);
  if (!v.is_number_integer()) fail(p, "expected an integer, got " + std::string(v.is_number() ? "a fraction" : type_name(v)));
  const long long i = v.get<long long>();
  if (i < lo || i > hi)
    fail(p, "value " + std::to_string(i) + " out of range [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
  return static_cast<int>(i);
}

bool boolean(const nlohmann::json& obj, const char* key, const std::string& path, std::optional<bool> fallback) {
  const std::string p = join(path, key);
  if (!has(obj, key)) {
    if (!fallback) fail(p, "missing required field");
    return *fallback;
  }
  const auto& v = obj.at(key);
  if (!v.is_boolean()) fail(p, "expected true or false, got " + type_name(v));
  return v.get<bool>();
}

std::string string(const nlohmann::json& obj, const char* key, const std::string& path,
                   std::optional<std::string> fallback) {
  const std::string p = join(path, key);
  if (!has(obj, key)) {
    if (!fallback) fail(p, "missing required field");
    return *fallback;
  }
  const auto& v = obj.at(key);
  if (!v.is_string()) fail(p, "expected a string, got " + type_name(v));
  return v.get<std::string>();
}

std::string choice(const nlohmann::json& obj, const char* key, const std::string& path, const char* what,
                   const std::vector<std::string>& choices, std::optional<std::string> fallback) {
  const std::string s = string(obj, key, path, fallback);
  for (const auto& c : choices)
    if (s == c) return s;
  fail(join(path, key), std::string("unknown ") + what + " '" + s + "' (expected one of: " + list(choices) + ")");
}

glm::dvec3 vec3(const nlohmann::json& obj, const char* key, const std::string& path,
                std::optional<glm::dvec3> fallback, double lo, double hi) {
  const std::string p = join(path, key);
  if (!has(obj, key)) {
    if (!fallback) fail(p, "missing required field");
    return *fallback;
  }
  const auto& v = obj.at(key);
  if (!v.is_array() || v.size() != 3) fail(p, "expected an array of 3 numbers");
  glm::dvec3 out;
  for (int i = 0; i < 3; ++i) {
    const std::string pi = index(p, static_cast<size_t>(i));
    if (!v[i].is_number()) fail(pi, "expected a number, got " + type_name(v[i]));
    out[i] = v[i].get<double>();
    if (!std::isfinite(out[i])) fail(pi, "not a finite number");
    if (out[i] < lo || out[i] > hi)
      fail(pi, "value " + format_number(out[i]) + " out of range [" + format_number(lo) + ", " + format_number(hi) + "]");
  }
  return out;
}

std::vector<double> numbers(const nlohmann::json& obj, const char* key, const std::string& path, double lo,
                            double hi, size_t min_count, size_t max_count) {
  const std::string p = join(path, key);
  const auto& v = require(obj, key, path);
  if (!v.is_array()) fail(p, "expected an array of numbers, got " + type_name(v));
  if (v.size() < min_count || v.size() > max_count)
    fail(p, "expected " + std::to_string(min_count) + ".." + std::to_string(max_count) + " values, got " +
                std::to_string(v.size()));
  std::vector<double> out;
  for (size_t i = 0; i < v.size(); ++i) {
    const std::string pi = index(p, i);
    if (!v[i].is_number()) fail(pi, "expected a number, got " + type_name(v[i]));
    const double d = v[i].get<double>();
    if (!std::isfinite(d)) fail(pi, "not a finite number");
    if (d < lo || d > hi)
      fail(pi, "value " + format_number(d) + " out of range [" + format_number(lo) + ", " + format_number(hi) + "]");
    out.push_back(d);
  }
  return out;
}

}  // namespace wtex::sim::json_fields
