// The strict JSON field reader shared by every parser of a project file
// (session.json, scene files). Each reader takes the JSON object, the key and
// the dotted path of the object ("material.specular") and either returns the
// value or throws FieldError naming "<path>.<key>" and the problem: missing,
// of the wrong type, out of range, or an unknown key.
//
// Error model: the throw is internal to a parser. Every parser runs its body
// inside read_fields(), which catches FieldError at the parser's API boundary
// and returns it as a wtex::Error "<file>: <field path>: <problem>", so no
// exception leaves a parser and the reading code stays one line per field.
#pragma once

#include <initializer_list>
#include <limits>
#include <new>
#include <optional>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include <glm/glm.hpp>
#include <nlohmann/json.hpp>

#include "common/core/result.h"

namespace wtex::json_fields {

using nlohmann::json;

inline constexpr double kUnbounded = std::numeric_limits<double>::infinity();

class FieldError : public std::runtime_error {
 public:
  FieldError(ErrorCode code, std::string path, const std::string& problem);
  ErrorCode code() const { return code_; }
  const std::string& path() const { return path_; }

 private:
  ErrorCode code_;
  std::string path_;
};

// "a.b" + "c" -> "a.b.c"; "" + "c" -> "c"; index form "lights[3]".
std::string join(const std::string& path, const std::string& key);
std::string index(const std::string& path, size_t i);

// "<file>: <path>: <problem>" ("(top level)" for the empty path): the one
// message shape of every field error, thrown or returned.
Error field_error(ErrorCode code, const std::string& file, const std::string& path, const std::string& problem);

// Throws FieldError (InvalidData unless another code is given).
[[noreturn]] void fail(const std::string& path, const std::string& problem, ErrorCode code = ErrorCode::InvalidData);

// Requires `j` to be an object whose keys are all in `allowed`.
void check_object(const json& j, const std::string& path, std::initializer_list<const char*> allowed);

bool has(const json& obj, const char* key);
// The member, or NotFound "required field is missing".
const json& require(const json& obj, const char* key, const std::string& path);
// The member, or nullptr when absent.
const json* optional(const json& obj, const char* key);

// --- single values (array elements, or members already looked up) -----------
double as_number(const json& v, const std::string& path, double lo = -kUnbounded, double hi = kUnbounded);
long long as_integer(const json& v, const std::string& path, long long lo, long long hi);
std::string as_string(const json& v, const std::string& path);
// An array, returned for iteration.
const json& as_array(const json& v, const std::string& path);
// 4 rows of 4 numbers (row-major, as written in files) into glm's column-major matrix.
glm::dmat4 as_mat4_rows(const json& v, const std::string& path);

// --- members ------------------------------------------------------------------
// `fallback` is returned when the key is absent; absent without a fallback is
// a missing required field. Numbers are finite and in [lo, hi]; integers are
// JSON integers (2.5 is refused) in [lo, hi].
double number(const json& obj, const char* key, const std::string& path, std::optional<double> fallback = {},
              double lo = -kUnbounded, double hi = kUnbounded);
int integer(const json& obj, const char* key, const std::string& path, std::optional<int> fallback = {},
            int lo = std::numeric_limits<int>::min(), int hi = std::numeric_limits<int>::max());
bool boolean(const json& obj, const char* key, const std::string& path, std::optional<bool> fallback = {});
std::string string(const json& obj, const char* key, const std::string& path,
                   std::optional<std::string> fallback = {});
// A string that must be one of `choices`; message:
//   "unknown <what> 'x' (expected one of: a, b, c)".
std::string choice(const json& obj, const char* key, const std::string& path, const char* what,
                   const std::vector<std::string>& choices, std::optional<std::string> fallback = {});
// Array of three finite numbers, each in [lo, hi].
glm::dvec3 vec3(const json& obj, const char* key, const std::string& path, std::optional<glm::dvec3> fallback = {},
                double lo = -kUnbounded, double hi = kUnbounded);
// Array of finite numbers in [lo, hi] with min_count..max_count entries.
std::vector<double> numbers(const json& obj, const char* key, const std::string& path, double lo = -kUnbounded,
                            double hi = kUnbounded, size_t min_count = 0,
                            size_t max_count = std::numeric_limits<size_t>::max());
std::vector<std::string> strings(const json& obj, const char* key, const std::string& path);
glm::dmat4 mat4_rows(const json& obj, const char* key, const std::string& path);

// Array of JSON integers, each in [lo, hi].
template <class Int = int>
std::vector<Int> integers(const json& obj, const char* key, const std::string& path,
                          Int lo = std::numeric_limits<Int>::min(), Int hi = std::numeric_limits<Int>::max()) {
  static_assert(std::is_integral_v<Int> && sizeof(Int) <= sizeof(long long));
  const std::string p = join(path, key);
  const json& v = as_array(require(obj, key, path), p);
  std::vector<Int> out;
  out.reserve(v.size());
  for (size_t i = 0; i < v.size(); ++i) out.push_back(static_cast<Int>(as_integer(v[i], index(p, i), lo, hi)));
  return out;
}

// --- the parser boundary --------------------------------------------------------
// Runs `parse` and returns its value, or the first FieldError as an Error
// "<file>: <path>: <problem>" with the error's code, or `every_code` for all
// errors when given (the scene parser reports every problem with its
// argument as InvalidArgument). A nlohmann exception (the readers check
// every type before reading, so this is a bug guard) and std::bad_alloc
// become errors too: nothing leaves a parser by exception.
template <class F>
auto read_fields(const std::string& file, F&& parse, std::optional<ErrorCode> every_code = std::nullopt)
    -> Result<std::invoke_result_t<F>> {
  try {
    return std::forward<F>(parse)();
  } catch (const FieldError& e) {
    return Error(every_code.value_or(e.code()), file + ": " + e.what());
  } catch (const json::exception& e) {
    return Error(every_code.value_or(ErrorCode::InvalidData), file + ": " + e.what());
  } catch (const std::bad_alloc&) {
    return Error(ErrorCode::OutOfMemory, file + ": out of host memory (std::bad_alloc)");
  }
}

// JSON forms written by the project's writers.
json mat4_to_rows(const glm::dmat4& m);
json vec3_to_json(const glm::dvec3& v);

}  // namespace wtex::json_fields
