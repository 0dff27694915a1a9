#include <gtest/gtest.h>

#include "runtime/vk_context.h"
#include "runtime_test_util.h"

namespace {
using wtex::runtime::choose_device;
using wtex::runtime::DeviceInfo;

TEST(DeviceSelection, PrefersDiscreteThenFallsBackToCpu) {
  std::vector<DeviceInfo> d = {{0, "llvmpipe", VK_PHYSICAL_DEVICE_TYPE_CPU},
                               {1, "Some iGPU", VK_PHYSICAL_DEVICE_TYPE_INTEGRATED_GPU},
                               {2, "Big dGPU", VK_PHYSICAL_DEVICE_TYPE_DISCRETE_GPU}};
  EXPECT_EQ(choose_device(d, "").value(), 2u);
  d.pop_back();
  EXPECT_EQ(choose_device(d, "").value(), 1u);
  d.pop_back();
  EXPECT_EQ(choose_device(d, "").value(), 0u);
}

TEST(DeviceSelection, ByIndexOrName) {
  std::vector<DeviceInfo> d = {{0, "llvmpipe (LLVM)", VK_PHYSICAL_DEVICE_TYPE_CPU},
                               {1, "Big dGPU", VK_PHYSICAL_DEVICE_TYPE_DISCRETE_GPU}};
  EXPECT_EQ(choose_device(d, "0").value(), 0u);
  EXPECT_EQ(choose_device(d, "llvmpipe").value(), 0u);
  EXPECT_FALSE(choose_device(d, "7").ok());
  EXPECT_FALSE(choose_device(d, "nvidia").ok());
  EXPECT_EQ(choose_device({}, "").error().code(), wtex::ErrorCode::NotFound);
}

TEST(DeviceSelection, LavapipeContextHasNoValidationFaults) {
  auto ctx = wtex::runtime::Context::create(runtime_test::test_context_options());
  ASSERT_TRUE(ctx.ok()) << ctx.error().message();
  EXPECT_TRUE(ctx.value()->validation_enabled());
  EXPECT_NE(ctx.value()->device_name().find("llvmpipe"), std::string::npos);
  EXPECT_EQ(ctx.value()->validation_faults(), 0u);
}

}  // namespace
