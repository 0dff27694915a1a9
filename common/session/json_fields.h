// Typed access to session.json values with errors that name the file and the
// field path ("<file>: images[3].exposure: expected a number, got string").
// Private to wtex_session.
#pragma once

#include <initializer_list>
#include <string>
#include <vector>

#include <glm/glm.hpp>
#include <nlohmann/json.hpp>

#include "common/core/result.h"

namespace wtex::session_json {

using nlohmann::json;

std::string join(const std::string& path, const std::string& key);  // "a.b" (or "b" at the top)
std::string at(const std::string& path, size_t index);              // "a[3]"

class FieldReader {
 public:
  explicit FieldReader(std::string what) : what_(std::move(what)) {}

  Error error(ErrorCode code, const std::string& path, const std::string& message) const;

  // The value must be an object whose keys are all in `allowed`.
  Status object(const json& v, const std::string& path,
                std::initializer_list<const char*> allowed) const;
  // Member lookup: NotFound error when required and absent; nullptr when
  // optional and absent.
  Result<const json*> member(const json& obj, const std::string& path, const char* key,
                             bool required) const;

  Result<double> number(const json& v, const std::string& path) const;  // finite
  Result<long long> integer(const json& v, const std::string& path) const;
  Result<std::string> string(const json& v, const std::string& path) const;
  Result<bool> boolean(const json& v, const std::string& path) const;
  Result<std::vector<double>> numbers(const json& v, const std::string& path) const;
  Result<std::vector<long long>> integers(const json& v, const std::string& path) const;
  Result<glm::dvec3> vec3(const json& v, const std::string& path) const;
  // 4 rows of 4 numbers (row-major, as in the file).
  Result<glm::dmat4> mat4_rows(const json& v, const std::string& path) const;
  Status array(const json& v, const std::string& path) const;

  const std::string& what() const { return what_; }

 private:
  std::string what_;
};

// JSON form of a matrix: 4 rows of 4.
json mat4_to_rows(const glm::dmat4& m);
json vec3_to_json(const glm::dvec3& v);

}  // namespace wtex::session_json
