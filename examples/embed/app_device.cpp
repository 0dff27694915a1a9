#include "app_device.h"

#include <cstdio>
#include <cstring>
#include <stdexcept>
#include <vector>

namespace {

void check(VkResult r, const char* what) {
  if (r != VK_SUCCESS) throw std::runtime_error(std::string(what) + " failed: VkResult " + std::to_string(r));
}

VKAPI_ATTR VkBool32 VKAPI_CALL count_message(VkDebugUtilsMessageSeverityFlagBitsEXT,
                                             VkDebugUtilsMessageTypeFlagsEXT,
                                             const VkDebugUtilsMessengerCallbackDataEXT* data, void* user) {
  static_cast<std::atomic<uint32_t>*>(user)->fetch_add(1);
  std::fprintf(stderr, "embed_gpu: validation: %s\n", data && data->pMessage ? data->pMessage : "?");
  return VK_FALSE;
}

VkDebugUtilsMessengerCreateInfoEXT messenger_info(std::atomic<uint32_t>* faults) {
  VkDebugUtilsMessengerCreateInfoEXT ci{VK_STRUCTURE_TYPE_DEBUG_UTILS_MESSENGER_CREATE_INFO_EXT};
  ci.messageSeverity = VK_DEBUG_UTILS_MESSAGE_SEVERITY_WARNING_BIT_EXT | VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT;
  ci.messageType = VK_DEBUG_UTILS_MESSAGE_TYPE_VALIDATION_BIT_EXT | VK_DEBUG_UTILS_MESSAGE_TYPE_PERFORMANCE_BIT_EXT;
  ci.pfnUserCallback = count_message;
  ci.pUserData = faults;
  return ci;
}

void create_instance(AppDevice& app, bool validation) {
  VkApplicationInfo info{VK_STRUCTURE_TYPE_APPLICATION_INFO};
  info.pApplicationName = "embed_gpu";
  info.apiVersion = VK_API_VERSION_1_1;
  const char* layer = "VK_LAYER_KHRONOS_validation";
  const char* extension = VK_EXT_DEBUG_UTILS_EXTENSION_NAME;
  VkDebugUtilsMessengerCreateInfoEXT dbg = messenger_info(app.faults.get());
  VkInstanceCreateInfo ci{VK_STRUCTURE_TYPE_INSTANCE_CREATE_INFO};
  ci.pApplicationInfo = &info;
  if (validation) {
    ci.pNext = &dbg;  // instance creation and destruction checked too
    ci.enabledLayerCount = 1;
    ci.ppEnabledLayerNames = &layer;
    ci.enabledExtensionCount = 1;
    ci.ppEnabledExtensionNames = &extension;
  }
  check(vkCreateInstance(&ci, nullptr, &app.vk.instance), "vkCreateInstance");
  if (!validation) return;
  auto create = reinterpret_cast<PFN_vkCreateDebugUtilsMessengerEXT>(
      vkGetInstanceProcAddr(app.vk.instance, "vkCreateDebugUtilsMessengerEXT"));
  if (!create) throw std::runtime_error("vkCreateDebugUtilsMessengerEXT is missing");
  check(create(app.vk.instance, &dbg, nullptr, &app.messenger), "vkCreateDebugUtilsMessengerEXT");
}

void pick_physical(AppDevice& app, const std::string& name) {
  uint32_t n = 0;
  check(vkEnumeratePhysicalDevices(app.vk.instance, &n, nullptr), "vkEnumeratePhysicalDevices");
  std::vector<VkPhysicalDevice> devices(n);
  check(vkEnumeratePhysicalDevices(app.vk.instance, &n, devices.data()), "vkEnumeratePhysicalDevices");
  for (VkPhysicalDevice d : devices) {
    VkPhysicalDeviceProperties p;
    vkGetPhysicalDeviceProperties(d, &p);
    if (name != p.deviceName) continue;
    uint32_t qn = 0;
    vkGetPhysicalDeviceQueueFamilyProperties(d, &qn, nullptr);
    std::vector<VkQueueFamilyProperties> families(qn);
    vkGetPhysicalDeviceQueueFamilyProperties(d, &qn, families.data());
    for (uint32_t f = 0; f < qn; ++f)
      if ((families[f].queueFlags & VK_QUEUE_GRAPHICS_BIT) && (families[f].queueFlags & VK_QUEUE_COMPUTE_BIT)) {
        app.vk.physical = d;
        app.vk.queue_family = f;
        return;
      }
  }
  throw std::runtime_error("no device '" + name + "' with a graphics + compute queue");
}

}  // namespace

AppDevice create_app_device(const std::string& device_name, bool validation) {
  AppDevice app;
  create_instance(app, validation);
  pick_physical(app, device_name);
  const float priority = 1.0f;
  VkDeviceQueueCreateInfo q{VK_STRUCTURE_TYPE_DEVICE_QUEUE_CREATE_INFO};
  q.queueFamilyIndex = app.vk.queue_family;
  q.queueCount = 1;
  q.pQueuePriorities = &priority;
  VkDeviceCreateInfo ci{VK_STRUCTURE_TYPE_DEVICE_CREATE_INFO};
  ci.queueCreateInfoCount = 1;
  ci.pQueueCreateInfos = &q;
  check(vkCreateDevice(app.vk.physical, &ci, nullptr, &app.vk.device), "vkCreateDevice");
  vkGetDeviceQueue(app.vk.device, app.vk.queue_family, 0, &app.vk.queue);
  return app;
}

void destroy_app_device(AppDevice& app) {
  if (app.vk.device) vkDestroyDevice(app.vk.device, nullptr);
  if (app.messenger) {
    auto destroy = reinterpret_cast<PFN_vkDestroyDebugUtilsMessengerEXT>(
        vkGetInstanceProcAddr(app.vk.instance, "vkDestroyDebugUtilsMessengerEXT"));
    if (destroy) destroy(app.vk.instance, app.messenger, nullptr);
  }
  if (app.vk.instance) vkDestroyInstance(app.vk.instance, nullptr);
  app.vk = {};
  app.messenger = VK_NULL_HANDLE;
}
