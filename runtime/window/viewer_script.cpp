#include "runtime/window/viewer_script.h"

#include <cmath>
#include <fstream>
#include <sstream>

#include "runtime/window/render_choice.h"

namespace wtex::runtime::window {

namespace {
Error bad(const std::string& name, int line, const std::string& what) {
  return make_error(ErrorCode::InvalidArgument, name + ":" + std::to_string(line) + ": " + what);
}

// Reads exactly `n` finite numbers and nothing else from the rest of the line.
bool numbers(std::istringstream& in, int n, double* out) {
  for (int i = 0; i < n; ++i)
    if (!(in >> out[i]) || !std::isfinite(out[i])) return false;
  std::string extra;
  return !(in >> extra);
}
}  // namespace

const char* script_help() {
  return "Script lines: SECONDS ACTION [ARGS]  ('#' comments; times since the first frame, non-decreasing).\n"
         "  orbit DAZ DEL | pan DX DY | dolly FACTOR | light DAZ DEL | view N | step AXIS DELTA | frame\n"
         "  at NAME VALUE (sampling axis NAME at VALUE, in its units)\n"
         "  resize W H (window size in screen units)\n"
         "  budget F | mode full|model|residual|diffuse|specular|error | open FILE.wtex\n"
         "  screenshot FILE.png [overlay] | quit\n"
         "Actions run one per frame, each at the first frame at or after its time; a screenshot captures the\n"
         "frame that shows every earlier action, without the overlay unless 'overlay' is given.";
}

Result<std::vector<ScriptAction>> parse_script(const std::string& text, const std::string& name) {
  std::vector<ScriptAction> out;
  std::istringstream lines(text);
  std::string raw;
  int line = 0;
  double last = 0;
  while (std::getline(lines, raw)) {
    ++line;
    if (const size_t hash = raw.find('#'); hash != std::string::npos) raw.resize(hash);
    std::istringstream in(raw);
    ScriptAction a;
    a.line = line;
    std::string verb;
    if (!(in >> a.at_seconds)) {
      std::string word;
      if (std::istringstream(raw) >> word) return bad(name, line, "expected 'SECONDS ACTION ...', got '" + word + "'");
      continue;  // blank or comment
    }
    if (!std::isfinite(a.at_seconds) || a.at_seconds < 0) return bad(name, line, "time must be a number >= 0");
    if (a.at_seconds < last) return bad(name, line, "times must not decrease");
    last = a.at_seconds;
    if (!(in >> verb)) return bad(name, line, "missing action after the time");
    double v[2] = {0, 0};
    if (verb == "orbit" || verb == "pan" || verb == "light" || verb == "step") {
      if (!numbers(in, 2, v)) return bad(name, line, verb + " takes two numbers");
      a.verb = verb == "orbit" ? ScriptVerb::Orbit : verb == "pan" ? ScriptVerb::Pan
             : verb == "light" ? ScriptVerb::Light : ScriptVerb::Step;
      if (a.verb == ScriptVerb::Step && (v[0] < 0 || v[0] != std::floor(v[0]) || v[1] != std::floor(v[1])))
        return bad(name, line, "step takes an axis index >= 0 and a whole number of samples");
    } else if (verb == "resize") {
      if (!numbers(in, 2, v) || !(v[0] >= 1 && v[1] >= 1 && v[0] <= 16384 && v[1] <= 16384) ||
          v[0] != std::floor(v[0]) || v[1] != std::floor(v[1]))
        return bad(name, line, "resize takes a width and a height in 1..16384");
      a.verb = ScriptVerb::Resize;
    } else if (verb == "dolly") {
      if (!numbers(in, 1, v) || !(v[0] > 0)) return bad(name, line, "dolly takes a factor > 0");
      a.verb = ScriptVerb::Dolly;
    } else if (verb == "view") {
      if (!numbers(in, 1, v) || v[0] < 0 || v[0] != std::floor(v[0])) return bad(name, line, "view takes an index >= 0");
      a.verb = ScriptVerb::View;
    } else if (verb == "budget") {
      if (!numbers(in, 1, v) || !(v[0] > 0 && v[0] <= 1)) return bad(name, line, "budget takes a fraction in (0, 1]");
      a.verb = ScriptVerb::Budget;
    } else if (verb == "mode") {
      in >> a.text;
      if (!parse_display_mode(a.text)) return bad(name, line, "unknown mode '" + a.text + "'");
      a.verb = ScriptVerb::Mode;
    } else if (verb == "open") {
      std::string extra;
      if (!(in >> a.text)) return bad(name, line, "open takes a .wtex file name");
      if (in >> extra) return bad(name, line, "open: unexpected '" + extra + "'");
      a.verb = ScriptVerb::Open;
    } else if (verb == "screenshot") {
      std::string flag, extra;
      if (!(in >> a.text)) return bad(name, line, "screenshot takes a file name");
      if (in >> flag) {
        if (flag != "overlay") return bad(name, line, "screenshot: the only option is 'overlay', got '" + flag + "'");
        a.overlay = true;
      }
      if (in >> extra) return bad(name, line, "screenshot: unexpected '" + extra + "'");
      a.verb = ScriptVerb::Screenshot;
    } else if (verb == "at") {
      if (!(in >> a.text) || !numbers(in, 1, v)) return bad(name, line, "at takes an axis name and a number");
      a.verb = ScriptVerb::At;
    } else if (verb == "quit" || verb == "frame") {
      if (!numbers(in, 0, v)) return bad(name, line, verb + " takes no arguments");
      a.verb = verb == "quit" ? ScriptVerb::Quit : ScriptVerb::Frame;
    } else {
      return bad(name, line, "unknown action '" + verb + "'");
    }
    a.a = v[0];
    a.b = v[1];
    out.push_back(a);
  }
  return out;
}

Result<std::vector<ScriptAction>> load_script(const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in) return make_error(ErrorCode::NotFound, path.string() + ": cannot open the script");
  std::stringstream ss;
  ss << in.rdbuf();
  return parse_script(ss.str(), path.string());
}

}  // namespace wtex::runtime::window
