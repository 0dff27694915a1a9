#include "common/json/fields.h"

#include <cmath>
#include <sstream>

namespace wtex::json_fields {
namespace {

std::string list(const std::vector<std::string>& items) {
  std::string out;
  for (size_t i = 0; i < items.size(); ++i) out += (i ? ", " : "") + items[i];
  return out;
}

std::string format_number(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

std::string shown(const std::string& path) { return path.empty() ? "(top level)" : path; }

// The member when present, else the fallback; absent without one is an error.
template <class T, class Read>
T member_or(const json& obj, const char* key, const std::string& path, const std::optional<T>& fallback,
            Read&& read) {
  if (const json* v = optional(obj, key)) return read(*v, join(path, key));
  if (!fallback) fail(join(path, key), "required field is missing", ErrorCode::NotFound);
  return *fallback;
}

}  // namespace

FieldError::FieldError(ErrorCode code, std::string path, const std::string& problem)
    : std::runtime_error(shown(path) + ": " + problem), code_(code), path_(std::move(path)) {}

std::string join(const std::string& path, const std::string& key) { return path.empty() ? key : path + "." + key; }
std::string index(const std::string& path, size_t i) { return path + "[" + std::to_string(i) + "]"; }

Error field_error(ErrorCode code, const std::string& file, const std::string& path, const std::string& problem) {
  return Error(code, file + ": " + shown(path) + ": " + problem);
}

void fail(const std::string& path, const std::string& problem, ErrorCode code) {
  throw FieldError(code, path, problem);
}

void check_object(const json& j, const std::string& path, std::initializer_list<const char*> allowed) {
  if (!j.is_object()) fail(path, std::string("expected an object, got ") + j.type_name());
  for (auto it = j.begin(); it != j.end(); ++it) {
    bool known = false;
    for (const char* a : allowed) known = known || it.key() == a;
    if (!known)
      fail(join(path, it.key()), "unknown field '" + it.key() + "' (allowed here: " +
                                     list(std::vector<std::string>(allowed.begin(), allowed.end())) + ")");
  }
}

bool has(const json& obj, const char* key) { return obj.is_object() && obj.contains(key); }

const json* optional(const json& obj, const char* key) {
  if (!obj.is_object()) return nullptr;
  auto it = obj.find(key);
  return it == obj.end() ? nullptr : &*it;
}

const json& require(const json& obj, const char* key, const std::string& path) {
  const json* v = optional(obj, key);
  if (!v) fail(join(path, key), "required field is missing", ErrorCode::NotFound);
  return *v;
}

double as_number(const json& v, const std::string& path, double lo, double hi) {
  if (!v.is_number()) fail(path, std::string("expected a number, got ") + v.type_name());
  const double d = v.get<double>();
  if (!std::isfinite(d)) fail(path, "must be finite");
  if (d < lo || d > hi)
    fail(path, "value " + format_number(d) + " out of range [" + format_number(lo) + ", " + format_number(hi) + "]");
  return d;
}

long long as_integer(const json& v, const std::string& path, long long lo, long long hi) {
  if (!v.is_number_integer())
    fail(path, "expected an integer, got " + (v.is_number() ? v.dump() : std::string(v.type_name())));
  // An unsigned value above the signed range would wrap in get<long long>().
  const bool huge = v.is_number_unsigned() &&
                    v.get<unsigned long long>() > static_cast<unsigned long long>(std::numeric_limits<long long>::max());
  const long long i = huge ? 0 : v.get<long long>();
  if (huge || i < lo || i > hi)
    fail(path, "value " + v.dump() + " out of range [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
  return i;
}

std::string as_string(const json& v, const std::string& path) {
  if (!v.is_string()) fail(path, std::string("expected a string, got ") + v.type_name());
  return v.get<std::string>();
}

const json& as_array(const json& v, const std::string& path) {
  if (!v.is_array()) fail(path, std::string("expected an array, got ") + v.type_name());
  return v;
}

glm::dmat4 as_mat4_rows(const json& v, const std::string& path) {
  if (!v.is_array() || v.size() != 4) fail(path, "expected 4 rows of 4 numbers");
  glm::dmat4 m(1.0);
  for (size_t r = 0; r < 4; ++r) {
    const std::string pr = index(path, r);
    if (!v[r].is_array() || v[r].size() != 4) fail(pr, "expected a row of 4 numbers");
    // glm is column-major: m[column][row].
    for (size_t c = 0; c < 4; ++c) m[static_cast<int>(c)][static_cast<int>(r)] = as_number(v[r][c], index(pr, c));
  }
  return m;
}

double number(const json& obj, const char* key, const std::string& path, std::optional<double> fallback, double lo,
              double hi) {
  return member_or(obj, key, path, fallback, [&](const json& v, const std::string& p) { return as_number(v, p, lo, hi); });
}

int integer(const json& obj, const char* key, const std::string& path, std::optional<int> fallback, int lo, int hi) {
  return member_or(obj, key, path, fallback,
                   [&](const json& v, const std::string& p) { return static_cast<int>(as_integer(v, p, lo, hi)); });
}

bool boolean(const json& obj, const char* key, const std::string& path, std::optional<bool> fallback) {
  return member_or(obj, key, path, fallback, [](const json& v, const std::string& p) {
    if (!v.is_boolean()) fail(p, std::string("expected true or false, got ") + v.type_name());
    return v.get<bool>();
  });
}

std::string string(const json& obj, const char* key, const std::string& path, std::optional<std::string> fallback) {
  return member_or(obj, key, path, fallback, as_string);
}

std::string choice(const json& obj, const char* key, const std::string& path, const char* what,
                   const std::vector<std::string>& choices, std::optional<std::string> fallback) {
  const std::string s = string(obj, key, path, std::move(fallback));
  for (const auto& c : choices)
    if (s == c) return s;
  fail(join(path, key), std::string("unknown ") + what + " '" + s + "' (expected one of: " + list(choices) + ")");
}

glm::dvec3 vec3(const json& obj, const char* key, const std::string& path, std::optional<glm::dvec3> fallback,
                double lo, double hi) {
  return member_or(obj, key, path, fallback, [&](const json& v, const std::string& p) {
    if (!v.is_array() || v.size() != 3) fail(p, "expected an array of 3 numbers");
    return glm::dvec3(as_number(v[0], index(p, 0), lo, hi), as_number(v[1], index(p, 1), lo, hi),
                      as_number(v[2], index(p, 2), lo, hi));
  });
}

std::vector<double> numbers(const json& obj, const char* key, const std::string& path, double lo, double hi,
                            size_t min_count, size_t max_count) {
  const std::string p = join(path, key);
  const json& v = require(obj, key, path);
  if (!v.is_array()) fail(p, std::string("expected an array of numbers, got ") + v.type_name());
  if (v.size() < min_count || v.size() > max_count)
    fail(p, "expected " + std::to_string(min_count) + ".." + std::to_string(max_count) + " values, got " +
                std::to_string(v.size()));
  std::vector<double> out;
  out.reserve(v.size());
  for (size_t i = 0; i < v.size(); ++i) out.push_back(as_number(v[i], index(p, i), lo, hi));
  return out;
}

std::vector<std::string> strings(const json& obj, const char* key, const std::string& path) {
  const std::string p = join(path, key);
  const json& v = as_array(require(obj, key, path), p);
  std::vector<std::string> out;
  out.reserve(v.size());
  for (size_t i = 0; i < v.size(); ++i) out.push_back(as_string(v[i], index(p, i)));
  return out;
}

glm::dmat4 mat4_rows(const json& obj, const char* key, const std::string& path) {
  return as_mat4_rows(require(obj, key, path), join(path, key));
}

json mat4_to_rows(const glm::dmat4& m) {
  json rows = json::array();
  for (int r = 0; r < 4; ++r) rows.push_back({m[0][r], m[1][r], m[2][r], m[3][r]});
  return rows;
}

json vec3_to_json(const glm::dvec3& v) { return json::array({v.x, v.y, v.z}); }

}  // namespace wtex::json_fields
