// GPU faults on the real error paths: the fault-injection layer
// (fault_layer.cpp) makes one Vulkan call fail (out of GPU or host memory,
// device lost) while the validation layer stays active below it. wtex-view
// must print an error naming the call, exit 1 (not crash, not hang) and leave
// no output file; the library must return the error, keep failing cleanly on
// a lost device and tear down without a crash.
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <optional>

#include <gtest/gtest.h>

#include "fault_env.h"
#include "runtime/view_setup.h"
#include "runtime/vk_resources.h"
#include "tests/runtime/headless/runtime_test_util.h"

namespace {
namespace fs = std::filesystem;
using fault_test::Fault;

fs::path report_path(const std::string& name) {
  const fs::path p = runtime_test::scratch() / ("fault_report_" + name + ".txt");
  fs::remove(p);
  return p;
}

// Output names in their own folder, so "nothing left" covers temporaries too.
struct Outputs {
  fs::path dir, image, timings;
  explicit Outputs(const std::string& name, const std::string& ext = ".png") {
    dir = runtime_test::scratch() / ("out_" + name);
    fs::remove_all(dir);
    fs::create_directories(dir);
    image = dir / ("frame" + ext);
    timings = dir / "timings.json";
  }
  std::string args() const { return " --headless --out " + image.string() + " --timings " + timings.string(); }
  std::vector<std::string> entries() const {
    std::vector<std::string> names;
    for (const auto& e : fs::directory_iterator(dir)) names.push_back(e.path().filename().string());
    return names;
  }
};

std::string view(const std::string& extra = "") {
  runtime_test::select_lavapipe();
  return runtime_test::bin("wtex-view").string() + " --validation " + runtime_test::sphere_container().string() + extra;
}

// Counts of the fault-able calls in a clean run of the same command.
std::map<std::string, long> clean_counts(const std::string& extra) {
  const fs::path report = report_path("clean");
  Outputs out("clean");
  std::string log;
  EXPECT_EQ(runtime_test::run(fault_test::layer_env_prefix(std::nullopt, report) + view(extra) + out.args(), &log), 0)
      << log;
  return fault_test::read_counts(report);
}

// `where`: the step the message must name besides the call ("" = any).
void expect_clean_failure(const Fault& fault, const std::string& extra, const std::string& words,
                          const std::string& where = "") {
  SCOPED_TRACE(fault.call + " #" + std::to_string(fault.after) + " " + fault.result);
  const fs::path report = report_path("fault");
  Outputs out("fault", extra.find(".exr") != std::string::npos ? ".exr" : ".png");
  std::string log;
  const int rc = runtime_test::run(fault_test::layer_env_prefix(fault, report) + view(extra) + out.args(), &log);
  ASSERT_TRUE(fault_test::report_has(report, "injected " + fault.call + " " + std::to_string(fault.after) + " " +
                                                 fault.result))
      << "the layer did not fire; log:\n" << log;
  EXPECT_EQ(rc, 1) << log;  // 1 = reported error; 128 = killed by a signal
  EXPECT_NE(log.find("wtex-view: "), std::string::npos) << log;
  EXPECT_NE(log.find(fault.call + " failed"), std::string::npos) << log;
  EXPECT_NE(log.find(fault.result + ": " + words), std::string::npos) << log;
  // The error's category says what happened, not "Unsupported".
  const std::string code = fault.result == "VK_ERROR_DEVICE_LOST" ? "DeviceLost: " : "OutOfMemory: ";
  EXPECT_NE(log.find(code), std::string::npos) << log;
  if (!where.empty()) {
    EXPECT_NE(log.find(where), std::string::npos) << log;
  }
  EXPECT_EQ(log.find("vulkan validation:"), std::string::npos) << "the error path broke a Vulkan rule:\n" << log;
  EXPECT_TRUE(out.entries().empty()) << "left behind: " << out.entries().front();
  // Every destructor ran through to the device and the instance.
  EXPECT_TRUE(fault_test::report_has(report, "destroyed device")) << log;
  EXPECT_TRUE(fault_test::report_has(report, "destroyed instance")) << log;
}

constexpr const char* kOom = "VK_ERROR_OUT_OF_DEVICE_MEMORY";
constexpr const char* kHostOom = "VK_ERROR_OUT_OF_HOST_MEMORY";
constexpr const char* kLost = "VK_ERROR_DEVICE_LOST";
constexpr const char* kOomWords = "out of GPU memory";
constexpr const char* kHostOomWords = "out of host memory";
constexpr const char* kLostWords = "the GPU device was lost";

TEST(FaultLayer, LoadsUnderValidationAndCountsWithoutChangingTheResult) {
  const fs::path report = report_path("plain");
  Outputs out("plain");
  std::string log;
  ASSERT_EQ(runtime_test::run(fault_test::layer_env_prefix(std::nullopt, report) + view() + out.args(), &log), 0) << log;
  EXPECT_TRUE(fs::exists(out.image));
  EXPECT_EQ(log.find("vulkan validation:"), std::string::npos) << log;
  const auto counts = fault_test::read_counts(report);
  ASSERT_TRUE(counts.count("vkAllocateMemory")) << "the layer is not in the chain";
  EXPECT_GT(counts.at("vkAllocateMemory"), 5);
  EXPECT_GT(counts.at("vkQueueSubmit"), 2);
  EXPECT_EQ(counts.at("vkQueueSubmit"), counts.at("vkQueueWaitIdle"));  // submit_and_wait pairs them
}

// Out of GPU memory at the first, a middle and the last allocation (the last
// is the read-back buffer of the finished frame).
TEST(WtexViewFaults, OutOfGpuMemoryAtAnyAllocation) {
  const long n = clean_counts("")["vkAllocateMemory"];
  ASSERT_GT(n, 2);
  for (long at : {0L, n / 2, n - 1}) expect_clean_failure({"vkAllocateMemory", at, kOom}, "", kOomWords);
}

TEST(WtexViewFaults, BufferAndImageCreationFailures) {
  auto counts = clean_counts("");
  ASSERT_GT(counts["vkCreateBuffer"], 1);
  ASSERT_GT(counts["vkCreateImage"], 1);
  expect_clean_failure({"vkCreateBuffer", counts["vkCreateBuffer"] / 2, kHostOom}, "", kHostOomWords);
  expect_clean_failure({"vkCreateImage", counts["vkCreateImage"] - 1, kOom}, "", kOomWords);
  expect_clean_failure({"vkMapMemory", counts["vkMapMemory"] - 1, kHostOom}, "", kHostOomWords);
}

// Device lost while the frame's decode + draw runs (the second-to-last wait:
// the last is the read-back), at its submit, and during the read-back.
TEST(WtexViewFaults, DeviceLostMidFrame) {
  auto counts = clean_counts("");
  const long waits = counts["vkQueueWaitIdle"];
  ASSERT_GT(waits, 2);
  expect_clean_failure({"vkQueueWaitIdle", waits - 2, kLost}, "", kLostWords, "rendering frame 1 of 1: ");
  expect_clean_failure({"vkQueueSubmit", waits - 2, kLost}, "", kLostWords, "rendering frame 1 of 1: ");
  expect_clean_failure({"vkQueueWaitIdle", waits - 1, kLost}, "", kLostWords, "reading back frame 1 of 1: ");
  expect_clean_failure({"vkQueueWaitIdle", 0, kLost}, "", kLostWords);  // the very first upload
}

// An orbit that loses the device in its last frame: the frames already
// rendered are not left at the output paths either.
TEST(WtexViewFaults, OrbitFailingInItsLastFrameLeavesNoFrames) {
  const std::string orbit = " --frames 3 --width 48 --height 40";
  auto counts = clean_counts(orbit);
  const long waits = counts["vkQueueWaitIdle"];
  ASSERT_GT(waits, 6);
  expect_clean_failure({"vkQueueWaitIdle", waits - 2, kLost}, orbit, kLostWords, "rendering frame 3 of 3: ");
  expect_clean_failure({"vkAllocateMemory", counts["vkAllocateMemory"] - 1, kOom}, orbit, kOomWords,
                       "reading back frame 3 of 3: ");
}

// The library API: the same faults come back as errors, a lost device keeps
// failing (no hang on the next frame or read-back), and the Viewer's
// destructor after the loss neither crashes nor trips validation.
class ViewerFaults : public ::testing::Test {
 protected:
  void SetUp() override { container_ = runtime_test::sphere_container(); }
  fs::path container_;

  // Waits a clean open (+ one rendered frame) makes, counted by the layer.
  long waits_of(bool render) {
    const fs::path report = report_path("lib_clean");
    fault_test::set_layer_env(std::nullopt, report);
    {
      auto ctx = runtime_test::test_context();
      auto v = wtex::runtime::Viewer::open(*ctx, container_, runtime_test::test_options());
      EXPECT_TRUE(v.ok()) << v.error().message();
      if (!v.ok()) return -1;
      if (render) {
        auto view = wtex::runtime::setup_view(v.value()->container(), {});
        EXPECT_TRUE(view.ok());
        auto t = v.value()->render(view.value());
        EXPECT_TRUE(t.ok()) << t.error().message();
      }
    }
    return fault_test::read_counts(report)["vkQueueWaitIdle"];
  }
};

TEST_F(ViewerFaults, OpenReportsOutOfGpuMemory) {
  const fs::path report = report_path("lib_oom");
  fault_test::set_layer_env(Fault{"vkAllocateMemory", 3, kOom}, report);
  {
    auto ctx = runtime_test::test_context();
    auto v = wtex::runtime::Viewer::open(*ctx, container_, runtime_test::test_options());
    ASSERT_FALSE(v.ok());
    EXPECT_NE(v.error().message().find("vkAllocateMemory failed"), std::string::npos) << v.error().message();
    EXPECT_NE(v.error().message().find(kOomWords), std::string::npos) << v.error().message();
    EXPECT_EQ(v.error().code(), wtex::ErrorCode::OutOfMemory) << v.error().message();
  }
  EXPECT_TRUE(fault_test::report_has(report, "injected vkAllocateMemory 3 VK_ERROR_OUT_OF_DEVICE_MEMORY"));
  EXPECT_TRUE(fault_test::report_has(report, "destroyed instance"));
}

TEST_F(ViewerFaults, DeviceLostInRenderStaysAnErrorAndTearsDownCleanly) {
  const long open_waits = waits_of(false), frame_waits = waits_of(true);
  ASSERT_GT(frame_waits, open_waits);
  const fs::path report = report_path("lib_lost");
  // The last wait of the first frame: its decode + draw submit.
  fault_test::set_layer_env(Fault{"vkQueueWaitIdle", frame_waits - 1, kLost}, report);
  {
    auto ctx = runtime_test::test_context();
    auto v = wtex::runtime::Viewer::open(*ctx, container_, runtime_test::test_options());
    ASSERT_TRUE(v.ok()) << v.error().message();
    auto view = wtex::runtime::setup_view(v.value()->container(), {});
    ASSERT_TRUE(view.ok());
    auto first = v.value()->render(view.value());
    ASSERT_FALSE(first.ok());
    EXPECT_NE(first.error().message().find("vkQueueWaitIdle failed"), std::string::npos) << first.error().message();
    EXPECT_NE(first.error().message().find(kLostWords), std::string::npos) << first.error().message();
    EXPECT_EQ(first.error().code(), wtex::ErrorCode::DeviceLost) << first.error().message();
    // The loss is sticky: the next frame and a read-back fail at once.
    auto second = v.value()->render(view.value());
    ASSERT_FALSE(second.ok());
    EXPECT_NE(second.error().message().find(kLost), std::string::npos) << second.error().message();
    EXPECT_EQ(second.error().code(), wtex::ErrorCode::DeviceLost) << second.error().message();
    auto frame = v.value()->read_frame();
    ASSERT_FALSE(frame.ok());
    EXPECT_NE(frame.error().message().find(kLost), std::string::npos) << frame.error().message();
    EXPECT_EQ(v.value()->context().validation_faults(), 0u);
  }
  EXPECT_TRUE(fault_test::report_has(report, "destroyed device"));
  EXPECT_TRUE(fault_test::report_has(report, "destroyed instance"));
}

// The program owns the device: containers opened one after another (and
// side by side) on one Context draw on its VkDevice, and the layer, which
// sees every device the loader creates, sees one.
TEST(ContextReuse, ContainersOpenedOnOneContextShareItsDevice) {
  const fs::path report = report_path("context_reuse");
  fault_test::set_layer_env(std::nullopt, report);
  {
    auto ctx = runtime_test::test_context();
    const VkDevice device = ctx->device();
    auto first = wtex::runtime::Viewer::open(*ctx, runtime_test::sphere_container(), runtime_test::test_options());
    ASSERT_TRUE(first.ok()) << first.error().message();
    auto view = wtex::runtime::setup_view(first.value()->container(), wtex::runtime::ViewRequest{3u, {}, {}, {}, 48, 48});
    ASSERT_TRUE(view.ok());
    ASSERT_TRUE(first.value()->render(view.value()).ok());
    // A second file while the first is still open (the window keeps the old
    // one until the new one has opened), then the first closed.
    const fs::path other = runtime_test::scratch() / "sphere_second_file.wtex";
    fs::copy_file(runtime_test::sphere_container(), other, fs::copy_options::overwrite_existing);
    auto second = wtex::runtime::Viewer::open(*ctx, other, runtime_test::test_options());
    ASSERT_TRUE(second.ok()) << second.error().message();
    first.value().reset();
    EXPECT_EQ(&second.value()->context(), ctx.get());
    EXPECT_EQ(second.value()->context().device(), device);
    auto t = second.value()->render(view.value());
    ASSERT_TRUE(t.ok()) << t.error().message();
    EXPECT_TRUE(t->decoded);
    EXPECT_EQ(ctx->validation_faults(), 0u);
  }
  std::ifstream in(report);
  std::string line;
  int devices = 0, instances = 0;
  while (std::getline(in, line)) {
    devices += line == "destroyed device";
    instances += line == "destroyed instance";
  }
  EXPECT_EQ(devices, 1) << "each open would otherwise have created its own device";
  EXPECT_EQ(instances, 1);
}

}  // namespace

namespace {

// Sizes that are valid for the program but above what the device can hold
// are refused with the limit named, before the call that would break a
// Vulkan rule (the validation layer would flag it) or fail with a bare code.
TEST(ResourceLimits, ImageAboveMaxResourceSizeAndBufferAboveTheHeapAreRefused) {
  auto ctx = wtex::runtime::Context::create(runtime_test::test_context_options());
  ASSERT_TRUE(ctx.ok()) << ctx.error().message();
  const wtex::runtime::Context& c = *ctx.value();
  // 16384² RGBA float = 4 GiB: within the extent limits, above lavapipe's
  // (and most GPUs') 2^32 - 1 byte maxResourceSize.
  auto image = wtex::runtime::create_image(
      c, {16384, 16384, 1, VK_FORMAT_R32G32B32A32_SFLOAT, VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT},
      "too large an image");
  ASSERT_FALSE(image.ok());
  EXPECT_EQ(image.error().code(), wtex::ErrorCode::LimitExceeded);
  EXPECT_NE(image.error().message().find("16384x16384x1 GPU image needs 4294967296 bytes"), std::string::npos)
      << image.error().message();
  VkPhysicalDeviceMemoryProperties mp;
  vkGetPhysicalDeviceMemoryProperties(c.physical(), &mp);
  uint64_t largest = 0;
  for (uint32_t h = 0; h < mp.memoryHeapCount; ++h) largest = std::max<uint64_t>(largest, mp.memoryHeaps[h].size);
  auto buffer = wtex::runtime::create_buffer(c, largest + 4096, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT,
                                             VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT, "too large a buffer");
  ASSERT_FALSE(buffer.ok());
  EXPECT_EQ(buffer.error().code(), wtex::ErrorCode::LimitExceeded);
  EXPECT_NE(buffer.error().message().find("more than the GPU memory heap's"), std::string::npos)
      << buffer.error().message();
  EXPECT_EQ(c.validation_faults(), 0u);
}

TEST(ResourceLimits, WtexViewRefusesAFrameAboveThePixelCapBeforeRendering) {
  Outputs out("huge");
  std::string log;
  const int rc = runtime_test::run(view(" --width 16384 --height 16384") + out.args(), &log);
  EXPECT_EQ(rc, 1) << log;
  EXPECT_NE(log.find("--width x --height must be at most 67108864 pixels"), std::string::npos) << log;
  EXPECT_TRUE(out.entries().empty());
}

}  // namespace
