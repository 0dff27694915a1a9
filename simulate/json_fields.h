// Strict field readers for the scene parser. Each reader takes the JSON object,
// the key and the dotted path of the object ("material.specular"), and throws
// FieldError with "<path>.<key>: <problem>" when the value is missing, of the
// wrong type or out of range. parse_scene() catches FieldError at its boundary
// and turns it into a wtex::Error naming the scene file; no exception leaves
// the parser.
#pragma once

#include <initializer_list>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include <glm/glm.hpp>
#include <nlohmann/json.hpp>

namespace wtex::sim::json_fields {

class FieldError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// "a.b" + "c" -> "a.b.c"; "" + "c" -> "c"; index form "lights[3]".
std::string join(const std::string& path, const std::string& key);
std::string index(const std::string& path, size_t i);

[[noreturn]] void fail(const std::string& path, const std::string& problem);

// Requires `j` to be an object whose keys are all in `allowed`.
void check_object(const nlohmann::json& j, const std::string& path, std::initializer_list<const char*> allowed);

bool has(const nlohmann::json& obj, const char* key);
const nlohmann::json& require(const nlohmann::json& obj, const char* key, const std::string& path);

// Finite number in [lo, hi]; `fallback` used when the key is absent (absent
// and no fallback: error).
double number(const nlohmann::json& obj, const char* key, const std::string& path, std::optional<double> fallback,
              double lo, double hi);
// Integer in [lo, hi] (a JSON float such as 3.5 is refused).
int integer(const nlohmann::json& obj, const char* key, const std::string& path, std::optional<int> fallback, int lo,
            int hi);
bool boolean(const nlohmann::json& obj, const char* key, const std::string& path, std::optional<bool> fallback);
std::string string(const nlohmann::json& obj, const char* key, const std::string& path,
                   std::optional<std::string> fallback);
// A string that must be one of `choices`; message:
//   "unknown <what> 'x' (expected one of: a, b, c)".
std::string choice(const nlohmann::json& obj, const char* key, const std::string& path, const char* what,
                   const std::vector<std::string>& choices, std::optional<std::string> fallback);
// Array of three finite numbers, each in [lo, hi].
glm::dvec3 vec3(const nlohmann::json& obj, const char* key, const std::string& path,
                std::optional<glm::dvec3> fallback, double lo, double hi);
// Array of finite numbers in [lo, hi] with min_count..max_count entries.
std::vector<double> numbers(const nlohmann::json& obj, const char* key, const std::string& path, double lo,
                            double hi, size_t min_count, size_t max_count);

}  // namespace wtex::sim::json_fields
