// Context::adopt: the runtime on an application's own Vulkan device
// (wavetex::GpuRenderer::open_on, docs/embedding.md).
#include <vector>

#include "runtime/vk_context.h"

namespace wtex::runtime {

namespace {

// The checks the application's objects must pass; the message names what is wrong.
Status check_external(const ExternalDevice& e, const VkPhysicalDeviceProperties& props) {
  if (VK_API_VERSION_MAJOR(props.apiVersion) == 1 && VK_API_VERSION_MINOR(props.apiVersion) < 1)
    return make_error(ErrorCode::Unsupported, std::string("device '") + props.deviceName +
                                                  "' supports Vulkan 1.0 only; the runtime's shaders need 1.1");
  uint32_t n = 0;
  vkGetPhysicalDeviceQueueFamilyProperties(e.physical, &n, nullptr);
  std::vector<VkQueueFamilyProperties> families(n);
  vkGetPhysicalDeviceQueueFamilyProperties(e.physical, &n, families.data());
  if (e.queue_family >= n)
    return make_error(ErrorCode::InvalidArgument, "queue family " + std::to_string(e.queue_family) + " of " +
                                                      std::to_string(n) + " does not exist");
  const VkQueueFlags need = VK_QUEUE_GRAPHICS_BIT | VK_QUEUE_COMPUTE_BIT;
  if ((families[e.queue_family].queueFlags & need) != need)
    return make_error(ErrorCode::Unsupported, "queue family " + std::to_string(e.queue_family) +
                                                  " is not a graphics + compute family");
  return ok_status();
}

}  // namespace

Result<std::unique_ptr<Context>> Context::adopt(const ExternalDevice& e) {
  if (!e.instance || !e.physical || !e.device || !e.queue)
    return make_error(ErrorCode::InvalidArgument, "the application's instance, physical device, device and queue "
                                                  "must all be given");
  std::unique_ptr<Context> c(new Context());
  c->owns_device_ = false;
  c->instance_ = e.instance;
  c->physical_ = e.physical;
  c->device_ = e.device;
  c->queue_ = e.queue;
  c->queue_family_ = e.queue_family;
  vkGetPhysicalDeviceProperties(e.physical, &c->props_);
  c->name_ = c->props_.deviceName;
  WTEX_TRY(check_external(e, c->props_));
  uint32_t n = 0;
  vkGetPhysicalDeviceQueueFamilyProperties(e.physical, &n, nullptr);
  std::vector<VkQueueFamilyProperties> families(n);
  vkGetPhysicalDeviceQueueFamilyProperties(e.physical, &n, families.data());
  if (families[e.queue_family].timestampValidBits > 0) c->timestamp_ns_ = c->props_.limits.timestampPeriod;
  WTEX_TRY(c->create_command_pool());
  return c;
}

}  // namespace wtex::runtime
