// Shared helpers of the Vulkan runtime tests: lavapipe selection, a small
// sphere container made with the real tools once per process, and running
// wtex-view.
#pragma once

#include <filesystem>
#include <memory>
#include <string>

#include "common/container/container_writer.h"
#include "runtime/viewer.h"

namespace runtime_test {

namespace fs = std::filesystem;

inline constexpr const char* kLavapipeIcd = "/usr/share/vulkan/icd.d/lvp_icd.x86_64.json";

// Sets VK_DRIVER_FILES to lavapipe unless the environment names a driver.
void select_lavapipe();

fs::path bin(const std::string& tool);
// Runs a shell command, returns its exit status; output captured in *log.
int run(const std::string& cmd, std::string* log = nullptr);
fs::path scratch();

// Sphere (400 faces), 36 turntable views, patch 8, 20000 coefficients.
// Variants: "separable" (the encoder's default; 3 levels, the unrolled patch
// shader), "separable_l2" (2 levels: the generic loop shader) and "mallat".
// Made once per process and variant with wtex-simulate + wtex-encode.
fs::path sphere_container(const std::string& variant = "separable");

// A small 2-axis container: the sphere (96 px) on a turntable of 8 steps
// of 45° under 3 lamps fixed in the lab that fire one at a time (the
// turntable-lights rig: axes turntable_deg × light_index), -m 8, 30000
// coefficients. Made once per process.
struct LampContainer {
  fs::path session, container;
};
const LampContainer& turntable_lights_container();

// A texel-session container: oren-nayar-4d.json (one 16x16 patch) shrunk to
// 4 light azimuths × 3 light zeniths (10, 35, 60°) × 4 view azimuths × 3
// view zeniths, --ratio 10. Made once per process; its session lies beside
// it in "session".
fs::path texel_container();

// The viewer's defaults (lavapipe is selected as a side effect).
wtex::runtime::ViewerOptions test_options();
// Validation on, lavapipe; the tests fail on any validation fault.
wtex::runtime::ContextOptions test_context_options();
// A Context with test_context_options(), as a program creates it once and
// opens its containers on it; throws (failing the test) when none can be made.
std::unique_ptr<wtex::runtime::Context> test_context();

// Writes a copy of `c` (mesh, atlas, reflection model, metadata) with
// `coefficients` in place of its own; throws on failure.
void write_with_coefficients(const wtex::container::ContainerView& c, wtex::container::CoefficientSet coefficients,
                             const fs::path& out);
// The coefficients of `cv` as Float32 entries holding the dequantized values
// (scale 1), in the same order.
wtex::container::CoefficientSet dequantized_coefficients(const wtex::container::CoefficientsView& cv);

// Renders `request` with each of two viewers and reads back both frames
// (a failure fails the calling test: check HasFatalFailure after it).
void render_each(std::unique_ptr<wtex::runtime::Viewer> (&viewers)[2], const wtex::runtime::ViewRequest& request,
                 wtex::ImageF (&frames)[2]);

}  // namespace runtime_test
