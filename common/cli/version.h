// The project version and the git revision of the sources a program was
// built from, baked in at build time (version_info.cmake) so that a figure or
// a bug report can name exactly which build produced it.
#pragma once

#include <string>

namespace wtex::cli {

const char* project_version();  // "0.1.0", from project() in CMakeLists.txt
const char* git_revision();     // `git describe --always --dirty`, or "unknown"

// "TOOL 0.1.0 (git REV)": what --version prints and JSON outputs record.
std::string version_line(const std::string& tool);

}  // namespace wtex::cli
