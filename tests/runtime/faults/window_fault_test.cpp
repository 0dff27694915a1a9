// GPU faults in the window (wtex-view without --headless, under Xvfb): the
// same layer as fault_injection_test.cpp fails one call while a scripted
// orbit runs. The window must print an error naming the call, exit 1 (not
// crash, not hang, not keep presenting) and tear the device and instance
// down.
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "fault_env.h"
#include "tests/runtime/headless/runtime_test_util.h"
#include "tests/runtime/window/xvfb_run.h"

namespace {
namespace fs = std::filesystem;
using fault_test::Fault;

// Eight orbit steps and a quit, all at time 0: a script runs one action per
// frame and waits for each PSNR reference inside its frame, so the session
// is the same nine frames (and the same Vulkan calls, up to the overlay's
// vertex buffers growing with its text, and one refining frame before the
// quit when the governor scaled the last orbit frame) however fast the
// machine is. With
// the steps 0.2 s apart, the frames in between depended on the speed (and
// on the frame-time governor's scale): a loaded run made fewer calls than
// half of an unloaded clean run's, and the fault never fired.
constexpr const char* kOrbit =
    "0 orbit 5 0\n0 orbit 5 0\n0 orbit 5 0\n0 orbit 5 0\n0 orbit 5 0\n0 orbit 5 0\n0 orbit 5 0\n0 orbit 5 0\n0 quit\n";

std::string window_cmd(const fs::path& report, const std::optional<Fault>& fault, const char* script_text = kOrbit) {
  runtime_test::select_lavapipe();
  const fs::path script = runtime_test::scratch() / "window_fault_script.txt";
  std::ofstream(script) << script_text;
  // env: xvfb-run runs its arguments as a command, not as a shell line.
  return "env " + fault_test::layer_env_prefix(fault, report) + "timeout 120 " + runtime_test::bin("wtex-view").string() + " " +
         runtime_test::sphere_container().string() + " --validation --width 160 --height 160 --script " +
         script.string();
}

fs::path fresh_report(const std::string& name) {
  const fs::path p = runtime_test::scratch() / ("window_fault_report_" + name + ".txt");
  fs::remove(p);
  return p;
}

TEST(WindowFaults, ErrorsMidSessionEndTheWindowCleanly) {
  // A clean run first: how many of each call the session makes.
  const fs::path clean = fresh_report("clean");
  std::string log;
  ASSERT_EQ(window_test::run_xvfb(window_cmd(clean, std::nullopt), &log), 0) << log;
  auto counts = fault_test::read_counts(clean);
  ASSERT_GT(counts["vkQueueSubmit"], 20) << "the window should have rendered and presented frames";
  ASSERT_GE(counts["vkWaitForFences"], 8) << "the presenter waits for each of the eight orbit frames";
  // A session that quits at once: what opening allocates. The overlay's
  // vertex buffers grow with its text, whose figures differ from run to run:
  // the fault goes at most half-way between the two counts, which every run
  // reaches, rather than at the clean run's last allocation.
  const fs::path opened = fresh_report("opened");
  ASSERT_EQ(window_test::run_xvfb(window_cmd(opened, std::nullopt, "0.0 quit\n"), &log), 0) << log;
  const long open_allocations = fault_test::read_counts(opened)["vkAllocateMemory"];
  const long session_allocations = counts["vkAllocateMemory"];
  std::printf("[ window ] vkAllocateMemory: %ld to open, %ld with the orbit; the orbit: vkQueueSubmit %ld, "
              "vkWaitForFences %ld, vkGetQueryPoolResults %ld\n",
              open_allocations, session_allocations, counts["vkQueueSubmit"], counts["vkWaitForFences"],
              counts["vkGetQueryPoolResults"]);
  ASSERT_GT(session_allocations, open_allocations) << "the orbit should allocate after the first frame";
  std::vector<Fault> faults = {
      {"vkQueueSubmit", counts["vkQueueSubmit"] / 2, "VK_ERROR_DEVICE_LOST"},      // mid-orbit
      {"vkWaitForFences", counts["vkWaitForFences"] / 2, "VK_ERROR_DEVICE_LOST"},  // the presenter's frame fence
      {"vkGetQueryPoolResults", counts["vkGetQueryPoolResults"] / 2, "VK_ERROR_DEVICE_LOST"},
  };
  // Out of GPU memory at allocations spread over the first half of the
  // orbit: the frame's staging uploads, and the overlay's vertex buffers
  // that ImGui's Vulkan backend allocates as they grow.
  for (long j = 1; j <= 4; ++j)
    faults.push_back({"vkAllocateMemory", open_allocations + (session_allocations - open_allocations) * j / 8,
                      "VK_ERROR_OUT_OF_DEVICE_MEMORY"});
  int in_imgui = 0;
  for (const Fault& f : faults) {
    SCOPED_TRACE(f.call + " #" + std::to_string(f.after) + " " + f.result);
    const fs::path report = fresh_report("fault");
    const int rc = window_test::run_xvfb(window_cmd(report, f), &log);
    ASSERT_TRUE(fault_test::report_has(report, "injected " + f.call + " " + std::to_string(f.after) + " " + f.result))
        << "the layer did not fire; log:\n" << log;
    EXPECT_EQ(rc, 1) << log;  // 1 = reported error; 124 = hung until timeout; 128+ = a signal
    EXPECT_NE(log.find("wtex-view: "), std::string::npos) << log;
    // "vkQueueSubmit (window frame) failed (VkResult -4, ...": the call, then
    // what it was for; inside ImGui's backend, which does not say which of
    // its calls failed, the backend and what it was doing.
    const size_t call_at = log.find("wtex-view: ");
    const bool imgui = log.find("the ImGui Vulkan backend (", call_at == std::string::npos ? 0 : call_at) != std::string::npos;
    in_imgui += imgui;
    EXPECT_TRUE(imgui || log.find(f.call, call_at == std::string::npos ? 0 : call_at) != std::string::npos) << log;
    EXPECT_NE(log.find(" failed (VkResult "), std::string::npos) << log;
    EXPECT_NE(log.find(f.result), std::string::npos) << log;
    EXPECT_NE(log.find(f.result == "VK_ERROR_DEVICE_LOST" ? "DeviceLost: " : "OutOfMemory: "), std::string::npos) << log;
    EXPECT_EQ(log.find("vulkan validation:"), std::string::npos) << "the error path broke a Vulkan rule:\n" << log;
    EXPECT_TRUE(fault_test::report_has(report, "destroyed device")) << log;
    EXPECT_TRUE(fault_test::report_has(report, "destroyed instance")) << log;
  }
  std::printf("[ window ] %d of the injected faults came from inside ImGui's Vulkan backend\n", in_imgui);
}

// The window owns one device: opening another file (here by the script's
// open, as a drop does) puts the new container on the same Context and
// shows it through the same presenter, so the layer, which sees every
// device the loader creates, sees one, and the swapchain is made once.
TEST(WindowFaults, OpeningAnotherFileKeepsTheDevice) {
  const fs::path second = runtime_test::scratch() / "window_second_file.wtex";
  fs::copy_file(runtime_test::sphere_container(), second, fs::copy_options::overwrite_existing);
  const fs::path timings = runtime_test::scratch() / "window_second_file_timings.json";
  const std::string script = "0.0 orbit 10 0\n0.1 open " + second.string() + "\n0.3 orbit 10 0\n0.5 quit\n";
  const fs::path report = fresh_report("second_file");
  std::string log;
  ASSERT_EQ(window_test::run_xvfb(window_cmd(report, std::nullopt, script.c_str()) + " --timings " + timings.string(),
                                  &log),
            0)
      << log;
  EXPECT_NE(log.find("opened " + second.string()), std::string::npos) << log;
  std::ifstream in(report);
  std::string line;
  int devices = 0;
  while (std::getline(in, line)) devices += line == "destroyed device";
  EXPECT_EQ(devices, 1) << "opening a file must not create a second device";
  std::ifstream t(timings);
  std::string json((std::istreambuf_iterator<char>(t)), std::istreambuf_iterator<char>());
  EXPECT_NE(json.find("\"swapchain_recreations\": 1"), std::string::npos) << json;
  EXPECT_NE(json.find("\"validation_messages\": 0"), std::string::npos) << json;
}

}  // namespace
