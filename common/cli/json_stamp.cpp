#include "common/cli/json_stamp.h"

#include "common/cli/version.h"

namespace wtex::cli {

void stamp_json(nlohmann::json& j, const std::string& schema_name, int schema_version, const std::string& tool) {
  j["schema"] = {{"name", schema_name}, {"version", schema_version}};
  j["tool"] = {{"name", tool}, {"version", std::string(project_version()) + " (git " + git_revision() + ")"}};
}

}  // namespace wtex::cli
