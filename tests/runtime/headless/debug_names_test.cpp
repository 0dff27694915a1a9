// Every Vulkan object the runtime creates carries a debug name
// (runtime/vk_object.h), so a validation message says which object it is
// about. A deliberate invalid command on a named buffer shows it: the
// validation layer rejects the call (and does not pass it to the driver)
// and its message names the buffer.
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "runtime/vk_resources.h"
#include "runtime_test_util.h"

namespace {
using namespace wtex::runtime;

VKAPI_ATTR VkBool32 VKAPI_CALL keep_message(VkDebugUtilsMessageSeverityFlagBitsEXT, VkDebugUtilsMessageTypeFlagsEXT,
                                            const VkDebugUtilsMessengerCallbackDataEXT* data, void* user) {
  auto* names = static_cast<std::vector<std::string>*>(user);
  if (data->pMessage) names->push_back(data->pMessage);
  for (uint32_t i = 0; i < data->objectCount; ++i)
    if (data->pObjects[i].pObjectName) names->push_back(data->pObjects[i].pObjectName);
  return VK_FALSE;
}

TEST(DebugNames, ValidationMessagesNameTheObject) {
  ContextOptions options = runtime_test::test_context_options();
  options.print_messages = false;  // the one message below is expected
  auto made = Context::create(options);
  ASSERT_TRUE(made.ok()) << made.error().message();
  const Context& ctx = *made.value();
  ASSERT_TRUE(ctx.names_objects()) << "validation brings VK_EXT_debug_utils";
  std::vector<std::string> seen;
  VkDebugUtilsMessengerCreateInfoEXT ci{VK_STRUCTURE_TYPE_DEBUG_UTILS_MESSENGER_CREATE_INFO_EXT};
  ci.messageSeverity = VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT;
  ci.messageType = VK_DEBUG_UTILS_MESSAGE_TYPE_VALIDATION_BIT_EXT;
  ci.pfnUserCallback = keep_message;
  ci.pUserData = &seen;
  auto create = reinterpret_cast<PFN_vkCreateDebugUtilsMessengerEXT>(
      vkGetInstanceProcAddr(ctx.instance(), "vkCreateDebugUtilsMessengerEXT"));
  auto destroy = reinterpret_cast<PFN_vkDestroyDebugUtilsMessengerEXT>(
      vkGetInstanceProcAddr(ctx.instance(), "vkDestroyDebugUtilsMessengerEXT"));
  ASSERT_TRUE(create && destroy);
  VkDebugUtilsMessengerEXT messenger = VK_NULL_HANDLE;
  ASSERT_EQ(create(ctx.instance(), &ci, nullptr, &messenger), VK_SUCCESS);
  {
    auto buffer = create_buffer(ctx, 64, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT,
                                "named probe buffer");
    ASSERT_TRUE(buffer.ok()) << buffer.error().message();
    const VkBuffer b = buffer->buffer;
    // A fill needs a buffer made for transfer writes, which this one is not.
    ASSERT_TRUE(ctx.submit_and_wait([&](VkCommandBuffer cb) { vkCmdFillBuffer(cb, b, 0, 4, 0); }).ok());
  }
  destroy(ctx.instance(), messenger, nullptr);
  bool named = false;
  for (const std::string& s : seen) named |= s.find("named probe buffer") != std::string::npos;
  EXPECT_TRUE(named) << (seen.empty() ? std::string("no validation message") : seen.front());
  EXPECT_GE(ctx.validation_faults(), 1u) << "the runtime's own counter saw the fault too";
}

}  // namespace
