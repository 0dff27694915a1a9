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

// Context::adopt on another context's objects (as on an application's):
// what it cannot use is refused with the reason; what it adopts it does not
// destroy, and the owner's validation messenger sees nothing wrong in its
// calls (creating and destroying its command pool, a submission).
TEST(DeviceSelection, AdoptedContextRefusesBadHandlesAndLeavesTheDeviceToItsOwner) {
  auto owner = wtex::runtime::Context::create(runtime_test::test_context_options());
  ASSERT_TRUE(owner.ok()) << owner.error().message();
  const wtex::runtime::Context& o = *owner.value();
  const wtex::runtime::ExternalDevice handles{o.instance(), o.physical(), o.device(), o.queue(), o.queue_family()};
  wtex::runtime::ExternalDevice no_device = handles;
  no_device.device = VK_NULL_HANDLE;
  EXPECT_EQ(wtex::runtime::Context::adopt(no_device).error().code(), wtex::ErrorCode::InvalidArgument);
  wtex::runtime::ExternalDevice bad_family = handles;
  bad_family.queue_family = 99;
  auto refused = wtex::runtime::Context::adopt(bad_family);
  ASSERT_FALSE(refused.ok());
  EXPECT_NE(refused.error().message().find("queue family 99"), std::string::npos) << refused.error().message();
  {
    auto adopted = wtex::runtime::Context::adopt(handles);
    ASSERT_TRUE(adopted.ok()) << adopted.error().message();
    EXPECT_EQ(adopted.value()->device(), o.device());
    EXPECT_EQ(adopted.value()->device_name(), o.device_name());
    EXPECT_TRUE(adopted.value()->submit_and_wait([](VkCommandBuffer) {}).ok());
  }
  // The device outlived the adopted context.
  EXPECT_TRUE(o.submit_and_wait([](VkCommandBuffer) {}).ok());
  EXPECT_EQ(o.validation_faults(), 0u);
}

}  // namespace
