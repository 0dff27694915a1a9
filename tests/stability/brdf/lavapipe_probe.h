// Runs shaders/brdf_stability_probe.comp on lavapipe (validation on) over a
// list of cases and reads the results back.
#pragma once

#include <vector>

#include "common/core/result.h"
#include "tests/stability/brdf/brdf_cases.h"

namespace wtex::stability {

struct ProbeRun {
  std::vector<BrdfOutputs> outputs;  // one per case
  uint32_t validation_faults = 0;    // WARNING/ERROR of validation or performance type
  std::string device;
};

// Selects lavapipe (VK_DRIVER_FILES, unless the environment names a driver).
Result<ProbeRun> run_probe_on_lavapipe(const std::vector<BrdfCase>& cases);

}  // namespace wtex::stability
