#include "fault_env.h"

#include <cstdlib>
#include <fstream>
#include <sstream>

namespace fault_test {

namespace {
constexpr const char* kLayerName = "VK_LAYER_WTEX_fault_injection";
}

std::string layer_env_prefix(const std::optional<Fault>& fault, const std::filesystem::path& report) {
  std::string env = std::string("VK_ADD_LAYER_PATH=") + WTEX_FAULT_LAYER_DIR + " VK_INSTANCE_LAYERS=" + kLayerName +
                    " WTEX_FAULT_REPORT=" + report.string() + " ";
  if (fault)
    env += "WTEX_FAULT_CALL=" + fault->call + " WTEX_FAULT_AFTER=" + std::to_string(fault->after) +
           " WTEX_FAULT_RESULT=" + fault->result + " ";
  return env;
}

void set_layer_env(const std::optional<Fault>& fault, const std::filesystem::path& report) {
  setenv("VK_ADD_LAYER_PATH", WTEX_FAULT_LAYER_DIR, 1);
  setenv("VK_INSTANCE_LAYERS", kLayerName, 1);
  setenv("WTEX_FAULT_REPORT", report.c_str(), 1);
  if (fault) {
    setenv("WTEX_FAULT_CALL", fault->call.c_str(), 1);
    setenv("WTEX_FAULT_AFTER", std::to_string(fault->after).c_str(), 1);
    setenv("WTEX_FAULT_RESULT", fault->result.c_str(), 1);
  } else {
    unsetenv("WTEX_FAULT_CALL");
    unsetenv("WTEX_FAULT_AFTER");
    unsetenv("WTEX_FAULT_RESULT");
  }
}

std::map<std::string, long> read_counts(const std::filesystem::path& report) {
  std::map<std::string, long> counts;
  std::ifstream in(report);
  std::string line;
  while (std::getline(in, line)) {
    std::istringstream words(line);
    std::string tag, call;
    long n = 0;
    if (words >> tag >> call >> n && tag == "count") counts[call] = n;
  }
  return counts;
}

bool report_has(const std::filesystem::path& report, const std::string& wanted) {
  std::ifstream in(report);
  std::string line;
  while (std::getline(in, line))
    if (line == wanted) return true;
  return false;
}

}  // namespace fault_test
