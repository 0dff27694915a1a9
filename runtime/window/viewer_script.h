// --script FILE: timed actions that drive the window without a user (CI
// tests, demo recordings). Format (docs/runtime.md, "Scripts"): one action
// per line, `SECONDS ACTION [ARGS]`, '#' starts a comment.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "common/core/result.h"

namespace wtex::runtime::window {

enum class ScriptVerb { Orbit, Pan, Dolly, Light, View, Step, Budget, Mode, Frame, Resize, Open, Screenshot, Quit, At };

struct ScriptAction {
  double at_seconds = 0;  // since the first frame; non-decreasing through the file
  ScriptVerb verb = ScriptVerb::Quit;
  double a = 0, b = 0;    // orbit/light: degrees; pan: pixels; dolly: factor; budget: fraction; view/step/resize: numbers
  std::string text;       // mode name, screenshot or container path, at: the axis name (a: its value)
  bool overlay = false;   // screenshot: include the ImGui overlay
  int line = 0;
};

// InvalidArgument naming `name`, the line and the problem.
Result<std::vector<ScriptAction>> parse_script(const std::string& text, const std::string& name);
Result<std::vector<ScriptAction>> load_script(const std::filesystem::path& path);

// What `--help` prints about the format.
const char* script_help();

}  // namespace wtex::runtime::window
