// Loading the fault-injection layer (fault_layer.cpp) into wtex-view or into
// this test process, and reading what it reported.
#pragma once

#include <filesystem>
#include <map>
#include <optional>
#include <string>

namespace fault_test {

struct Fault {
  std::string call;    // e.g. "vkAllocateMemory"
  long after = 0;      // successful calls before the failing one
  std::string result;  // e.g. "VK_ERROR_DEVICE_LOST"
};

// "VAR=value ... " to put before a shell command: the layer path, the layer
// enabled, its report file and, when given, the fault.
std::string layer_env_prefix(const std::optional<Fault>& fault, const std::filesystem::path& report);
// The same variables set (or the fault ones cleared) in this process, for the
// library API; the loader and the layer read them at vkCreateInstance.
void set_layer_env(const std::optional<Fault>& fault, const std::filesystem::path& report);

// The report's "count CALL N" lines (the last device's).
std::map<std::string, long> read_counts(const std::filesystem::path& report);
bool report_has(const std::filesystem::path& report, const std::string& line);

}  // namespace fault_test
