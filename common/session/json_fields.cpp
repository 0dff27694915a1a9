#include "common/session/json_fields.h"

#include <cmath>

namespace wtex::session_json {

std::string join(const std::string& path, const std::string& key) {
  return path.empty() ? key : path + "." + key;
}

std::string at(const std::string& path, size_t index) {
  return path + "[" + std::to_string(index) + "]";
}

Error FieldReader::error(ErrorCode code, const std::string& path, const std::string& message) const {
  return Error(code, what_ + ": " + (path.empty() ? std::string("(top level)") : path) + ": " + message);
}

namespace {

std::string got(const json& v) { return std::string("got ") + v.type_name(); }

}  // namespace

Status FieldReader::object(const json& v, const std::string& path,
                           std::initializer_list<const char*> allowed) const {
  if (!v.is_object()) return error(ErrorCode::InvalidData, path, "expected an object, " + got(v));
  for (auto it = v.begin(); it != v.end(); ++it) {
    bool known = false;
    for (const char* k : allowed) known = known || it.key() == k;
    if (!known) {
      std::string list;
      for (const char* k : allowed) list += (list.empty() ? "" : ", ") + std::string(k);
      return error(ErrorCode::InvalidData, join(path, it.key()),
                   "unknown field (allowed here: " + list + ")");
    }
  }
  return ok_status();
}

Result<const json*> FieldReader::member(const json& obj, const std::string& path, const char* key,
                                        bool required) const {
  auto it = obj.find(key);
  if (it == obj.end()) {
    if (required) return error(ErrorCode::NotFound, join(path, key), "required field is missing");
    return static_cast<const json*>(nullptr);
  }
  return &*it;
}

Result<double> FieldReader::number(const json& v, const std::string& path) const {
  if (!v.is_number()) return error(ErrorCode::InvalidData, path, "expected a number, " + got(v));
  const double d = v.get<double>();
  if (!std::isfinite(d)) return error(ErrorCode::InvalidData, path, "must be finite");
  return d;
}

Result<long long> FieldReader::integer(const json& v, const std::string& path) const {
  if (!v.is_number_integer())
    return error(ErrorCode::InvalidData, path,
                 "expected an integer, " + (v.is_number() ? "got " + v.dump() : got(v)));
  if (v.is_number_unsigned() && v.get<unsigned long long>() > 0x7fffffffffffffffull)
    return error(ErrorCode::InvalidData, path, "integer is too large");
  return v.get<long long>();
}

Result<std::string> FieldReader::string(const json& v, const std::string& path) const {
  if (!v.is_string()) return error(ErrorCode::InvalidData, path, "expected a string, " + got(v));
  return v.get<std::string>();
}

Result<bool> FieldReader::boolean(const json& v, const std::string& path) const {
  if (!v.is_boolean()) return error(ErrorCode::InvalidData, path, "expected true or false, " + got(v));
  return v.get<bool>();
}

Status FieldReader::array(const json& v, const std::string& path) const {
  if (!v.is_array()) return error(ErrorCode::InvalidData, path, "expected an array, " + got(v));
  return ok_status();
}

Result<std::vector<double>> FieldReader::numbers(const json& v, const std::string& path) const {
  WTEX_TRY(array(v, path));
  std::vector<double> out;
  out.reserve(v.size());
  for (size_t i = 0; i < v.size(); ++i) {
    auto d = number(v[i], at(path, i));
    if (!d) return d.error();
    out.push_back(*d);
  }
  return out;
}

Result<std::vector<long long>> FieldReader::integers(const json& v, const std::string& path) const {
  WTEX_TRY(array(v, path));
  std::vector<long long> out;
  out.reserve(v.size());
  for (size_t i = 0; i < v.size(); ++i) {
    auto d = integer(v[i], at(path, i));
    if (!d) return d.error();
    out.push_back(*d);
  }
  return out;
}

Result<glm::dvec3> FieldReader::vec3(const json& v, const std::string& path) const {
  auto n = numbers(v, path);
  if (!n) return n.error();
  if (n->size() != 3)
    return error(ErrorCode::InvalidData, path,
                 "expected 3 numbers, got " + std::to_string(n->size()));
  return glm::dvec3((*n)[0], (*n)[1], (*n)[2]);
}

Result<glm::dmat4> FieldReader::mat4_rows(const json& v, const std::string& path) const {
  WTEX_TRY(array(v, path));
  if (v.size() != 4)
    return error(ErrorCode::InvalidData, path, "expected 4 rows, got " + std::to_string(v.size()));
  glm::dmat4 m(1.0);
  for (size_t r = 0; r < 4; ++r) {
    auto row = numbers(v[r], at(path, r));
    if (!row) return row.error();
    if (row->size() != 4)
      return error(ErrorCode::InvalidData, at(path, r),
                   "expected 4 numbers, got " + std::to_string(row->size()));
    // glm is column-major: m[column][row].
    for (size_t c = 0; c < 4; ++c) m[static_cast<int>(c)][static_cast<int>(r)] = (*row)[c];
  }
  return m;
}

json mat4_to_rows(const glm::dmat4& m) {
  json rows = json::array();
  for (int r = 0; r < 4; ++r) rows.push_back({m[0][r], m[1][r], m[2][r], m[3][r]});
  return rows;
}

json vec3_to_json(const glm::dvec3& v) { return json::array({v.x, v.y, v.z}); }

}  // namespace wtex::session_json
