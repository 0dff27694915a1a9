// What every JSON file a tool writes starts with, so that a reader can tell
// what the file is and which build wrote it:
//   "schema": {"name": NAME, "version": N}, "tool": {"name": TOOL, "version": "0.1.0 (git REV)"}
// A schema's version goes up when a key changes meaning or goes away.
#pragma once

#include <string>

#include <nlohmann/json.hpp>

namespace wtex::cli {

// Adds the two keys to the object `j` (which must be an object).
void stamp_json(nlohmann::json& j, const std::string& schema_name, int schema_version, const std::string& tool);

}  // namespace wtex::cli
