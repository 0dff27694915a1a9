#include "runtime/vk_context.h"

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <cstring>

namespace wtex::runtime {

Error vk_error(VkResult r, const std::string& what) {
  // The results a working program can still meet at run time get a name, a
  // hint and their own error code, so that running out of GPU memory or
  // losing the device reads as what it is; the rest are Unsupported (the
  // device cannot do what was asked).
  std::string name;
  ErrorCode code = ErrorCode::Unsupported;
  switch (r) {
    case VK_ERROR_OUT_OF_HOST_MEMORY:
      name = "VK_ERROR_OUT_OF_HOST_MEMORY: out of host memory";
      code = ErrorCode::OutOfMemory;
      break;
    case VK_ERROR_OUT_OF_DEVICE_MEMORY:
      name = "VK_ERROR_OUT_OF_DEVICE_MEMORY: out of GPU memory (try a smaller --budget or object)";
      code = ErrorCode::OutOfMemory;
      break;
    case VK_ERROR_DEVICE_LOST:
      name = "VK_ERROR_DEVICE_LOST: the GPU device was lost (driver reset or hang)";
      code = ErrorCode::DeviceLost;
      break;
    case VK_ERROR_INITIALIZATION_FAILED: name = "VK_ERROR_INITIALIZATION_FAILED"; break;
    default: break;
  }
  return make_error(code, what + " failed (VkResult " + std::to_string(static_cast<int>(r)) +
                              (name.empty() ? "" : ", " + name) + ")");
}

namespace {
constexpr const char* kValidationLayer = "VK_LAYER_KHRONOS_validation";

VKAPI_ATTR VkBool32 VKAPI_CALL on_message(VkDebugUtilsMessageSeverityFlagBitsEXT severity,
                                          VkDebugUtilsMessageTypeFlagsEXT type,
                                          const VkDebugUtilsMessengerCallbackDataEXT* data, void* user) {
  auto* counter = static_cast<MessageCounter*>(user);
  const bool serious = severity & (VK_DEBUG_UTILS_MESSAGE_SEVERITY_WARNING_BIT_EXT |
                                   VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT);
  const bool checked = type & (VK_DEBUG_UTILS_MESSAGE_TYPE_VALIDATION_BIT_EXT |
                               VK_DEBUG_UTILS_MESSAGE_TYPE_PERFORMANCE_BIT_EXT);
  if (serious && checked) {
    counter->faults.fetch_add(1);
    if (counter->print) std::fprintf(stderr, "vulkan validation: %s\n", data && data->pMessage ? data->pMessage : "?");
  }
  return VK_FALSE;
}

VkDebugUtilsMessengerCreateInfoEXT messenger_info(MessageCounter* counter) {
  VkDebugUtilsMessengerCreateInfoEXT ci{VK_STRUCTURE_TYPE_DEBUG_UTILS_MESSENGER_CREATE_INFO_EXT};
  ci.messageSeverity = VK_DEBUG_UTILS_MESSAGE_SEVERITY_WARNING_BIT_EXT | VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT;
  ci.messageType = VK_DEBUG_UTILS_MESSAGE_TYPE_GENERAL_BIT_EXT | VK_DEBUG_UTILS_MESSAGE_TYPE_VALIDATION_BIT_EXT |
                   VK_DEBUG_UTILS_MESSAGE_TYPE_PERFORMANCE_BIT_EXT;
  ci.pfnUserCallback = on_message;
  ci.pUserData = counter;
  return ci;
}

bool instance_extension_available(const char* name) {
  uint32_t n = 0;
  vkEnumerateInstanceExtensionProperties(nullptr, &n, nullptr);
  std::vector<VkExtensionProperties> extensions(n);
  vkEnumerateInstanceExtensionProperties(nullptr, &n, extensions.data());
  for (const auto& e : extensions)
    if (std::strcmp(e.extensionName, name) == 0) return true;
  return false;
}

bool layer_available(const char* name) {
  uint32_t n = 0;
  vkEnumerateInstanceLayerProperties(&n, nullptr);
  std::vector<VkLayerProperties> layers(n);
  vkEnumerateInstanceLayerProperties(&n, layers.data());
  for (const auto& l : layers)
    if (std::strcmp(l.layerName, name) == 0) return true;
  return false;
}
}  // namespace

int device_type_rank(VkPhysicalDeviceType type) {
  switch (type) {
    case VK_PHYSICAL_DEVICE_TYPE_DISCRETE_GPU: return 4;
    case VK_PHYSICAL_DEVICE_TYPE_INTEGRATED_GPU: return 3;
    case VK_PHYSICAL_DEVICE_TYPE_VIRTUAL_GPU: return 2;
    case VK_PHYSICAL_DEVICE_TYPE_CPU: return 1;
    default: return 0;
  }
}

Result<uint32_t> choose_device(const std::vector<DeviceInfo>& devices, const std::string& request) {
  if (devices.empty()) return make_error(ErrorCode::NotFound, "no Vulkan device found (is a Vulkan driver installed? VK_DRIVER_FILES?)");
  if (request.empty()) {
    uint32_t best = 0;
    for (uint32_t i = 1; i < devices.size(); ++i)
      if (device_type_rank(devices[i].type) > device_type_rank(devices[best].type)) best = i;
    return best;
  }
  const bool digits = std::all_of(request.begin(), request.end(), [](char c) { return std::isdigit(static_cast<unsigned char>(c)); });
  if (digits) {
    const unsigned long i = std::stoul(request);
    if (i < devices.size()) return static_cast<uint32_t>(i);
    return make_error(ErrorCode::NotFound, "--device " + request + ": only " + std::to_string(devices.size()) + " Vulkan device(s)");
  }
  for (uint32_t i = 0; i < devices.size(); ++i)
    if (devices[i].name.find(request) != std::string::npos) return i;
  std::string names;
  for (const auto& d : devices) names += (names.empty() ? "" : ", ") + d.name;
  return make_error(ErrorCode::NotFound, "--device " + request + " matches none of: " + names);
}

Result<std::unique_ptr<Context>> Context::create(const ContextOptions& options) {
  std::unique_ptr<Context> c(new Context());
  c->counter_->print = options.print_messages;
  WTEX_TRY(c->create_instance(options));
  WTEX_TRY(c->pick_physical(options.device));
  WTEX_TRY(c->create_device(options.device_extensions));
  c->name_own_objects();
  return c;
}

Status Context::create_instance(const ContextOptions& o) {
  VkApplicationInfo app{VK_STRUCTURE_TYPE_APPLICATION_INFO};
  app.pApplicationName = "wtex-view";
  app.apiVersion = VK_API_VERSION_1_1;
  std::vector<const char*> layers, extensions;
  VkDebugUtilsMessengerCreateInfoEXT dbg = messenger_info(counter_.get());
  VkInstanceCreateInfo ci{VK_STRUCTURE_TYPE_INSTANCE_CREATE_INFO};
  if (o.validation) {
    if (!layer_available(kValidationLayer))
      return make_error(ErrorCode::Unsupported, std::string("validation requested but ") + kValidationLayer +
                                                    " is not installed (apt-get install vulkan-validationlayers)");
    layers.push_back(kValidationLayer);
    // In pNext so that instance creation and destruction are checked too.
    ci.pNext = &dbg;
    validation_ = true;
  }
  // Debug utils carry the messenger and the objects' debug names; the
  // validation layer provides them, and so may the driver or loader.
  const bool debug_utils = o.validation || instance_extension_available(VK_EXT_DEBUG_UTILS_EXTENSION_NAME);
  if (debug_utils) extensions.push_back(VK_EXT_DEBUG_UTILS_EXTENSION_NAME);
  for (const std::string& e : o.instance_extensions) extensions.push_back(e.c_str());
  ci.pApplicationInfo = &app;
  ci.enabledLayerCount = static_cast<uint32_t>(layers.size());
  ci.ppEnabledLayerNames = layers.data();
  ci.enabledExtensionCount = static_cast<uint32_t>(extensions.size());
  ci.ppEnabledExtensionNames = extensions.data();
  const VkResult r = vkCreateInstance(&ci, nullptr, &instance_);
  if (r == VK_ERROR_INCOMPATIBLE_DRIVER || r == VK_ERROR_INITIALIZATION_FAILED)
    return make_error(ErrorCode::NotFound, "no Vulkan driver could be loaded (vkCreateInstance: " +
                                               std::to_string(static_cast<int>(r)) + "; check VK_DRIVER_FILES)");
  WTEX_VK(r, "vkCreateInstance");
  if (o.validation) {
    auto create = reinterpret_cast<PFN_vkCreateDebugUtilsMessengerEXT>(
        vkGetInstanceProcAddr(instance_, "vkCreateDebugUtilsMessengerEXT"));
    if (!create) return make_error(ErrorCode::Unsupported, "vkCreateDebugUtilsMessengerEXT is missing");
    WTEX_VK(create(instance_, &dbg, nullptr, &messenger_), "vkCreateDebugUtilsMessengerEXT");
  }
  if (debug_utils)
    set_object_name_ = reinterpret_cast<PFN_vkSetDebugUtilsObjectNameEXT>(
        vkGetInstanceProcAddr(instance_, "vkSetDebugUtilsObjectNameEXT"));
  return ok_status();
}

Status Context::pick_physical(const std::string& request) {
  uint32_t n = 0;
  WTEX_VK(vkEnumeratePhysicalDevices(instance_, &n, nullptr), "vkEnumeratePhysicalDevices");
  std::vector<VkPhysicalDevice> handles(n);
  if (n) WTEX_VK(vkEnumeratePhysicalDevices(instance_, &n, handles.data()), "vkEnumeratePhysicalDevices");
  std::vector<DeviceInfo> infos;
  for (uint32_t i = 0; i < n; ++i) {
    VkPhysicalDeviceProperties p;
    vkGetPhysicalDeviceProperties(handles[i], &p);
    infos.push_back({i, p.deviceName, p.deviceType});
  }
  auto chosen = choose_device(infos, request);
  if (!chosen) return chosen.error();
  physical_ = handles[chosen.value()];
  vkGetPhysicalDeviceProperties(physical_, &props_);
  name_ = props_.deviceName;
  uint32_t qn = 0;
  vkGetPhysicalDeviceQueueFamilyProperties(physical_, &qn, nullptr);
  std::vector<VkQueueFamilyProperties> qf(qn);
  vkGetPhysicalDeviceQueueFamilyProperties(physical_, &qn, qf.data());
  for (uint32_t i = 0; i < qn; ++i)
    if ((qf[i].queueFlags & VK_QUEUE_GRAPHICS_BIT) && (qf[i].queueFlags & VK_QUEUE_COMPUTE_BIT)) {
      queue_family_ = i;
      if (qf[i].timestampValidBits > 0) timestamp_ns_ = props_.limits.timestampPeriod;
      return ok_status();
    }
  return make_error(ErrorCode::Unsupported, "device '" + name_ + "' has no graphics+compute queue");
}

Status Context::create_device(const std::vector<std::string>& extensions) {
  const float priority = 1.0f;
  VkDeviceQueueCreateInfo q{VK_STRUCTURE_TYPE_DEVICE_QUEUE_CREATE_INFO};
  q.queueFamilyIndex = queue_family_;
  q.queueCount = 1;
  q.pQueuePriorities = &priority;
  VkDeviceCreateInfo ci{VK_STRUCTURE_TYPE_DEVICE_CREATE_INFO};
  ci.queueCreateInfoCount = 1;
  ci.pQueueCreateInfos = &q;
  std::vector<const char*> names;
  for (const std::string& e : extensions) names.push_back(e.c_str());
  ci.enabledExtensionCount = static_cast<uint32_t>(names.size());
  ci.ppEnabledExtensionNames = names.data();
  WTEX_VK(vkCreateDevice(physical_, &ci, nullptr, &device_), "vkCreateDevice");
  vkGetDeviceQueue(device_, queue_family_, 0, &queue_);
  return create_command_pool();
}

Status Context::create_command_pool() {
  VkCommandPoolCreateInfo pi{VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO};
  pi.flags = VK_COMMAND_POOL_CREATE_RESET_COMMAND_BUFFER_BIT;
  pi.queueFamilyIndex = queue_family_;
  WTEX_VK(vkCreateCommandPool(device_, &pi, nullptr, &pool_), "vkCreateCommandPool");
  return ok_status();
}

void Context::name_object(VkObjectType type, uint64_t handle, const std::string& name) const {
  if (!set_object_name_ || handle == 0) return;
  VkDebugUtilsObjectNameInfoEXT info{VK_STRUCTURE_TYPE_DEBUG_UTILS_OBJECT_NAME_INFO_EXT};
  info.objectType = type;
  info.objectHandle = handle;
  info.pObjectName = name.c_str();
  // A name is a debugging aid: a failure to set one (out of host memory)
  // must not fail the work, so the result is not checked.
  (void)set_object_name_(device_, &info);
}

// The device-level objects only: the loader hands instance-level handles
// (the instance, the physical device) to the driver without unwrapping
// them, and lavapipe then crashes on the name.
void Context::name_own_objects() const {
  name_object(VK_OBJECT_TYPE_DEVICE, reinterpret_cast<uint64_t>(device_), "wtex device");
  name_object(VK_OBJECT_TYPE_QUEUE, reinterpret_cast<uint64_t>(queue_), "graphics+compute queue");
  name_object(VK_OBJECT_TYPE_COMMAND_POOL, reinterpret_cast<uint64_t>(pool_), "command pool");
}

Status Context::submit_and_wait(const std::function<void(VkCommandBuffer)>& record) const {
  VkCommandBufferAllocateInfo ai{VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO};
  ai.commandPool = pool_;
  ai.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
  ai.commandBufferCount = 1;
  VkCommandBuffer cb;
  WTEX_VK(vkAllocateCommandBuffers(device_, &ai, &cb), "vkAllocateCommandBuffers");
  name_object(VK_OBJECT_TYPE_COMMAND_BUFFER, reinterpret_cast<uint64_t>(cb), "one-time submission");
  VkCommandBufferBeginInfo bi{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
  bi.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
  // Begin and end can fail for lack of memory; the command buffer is freed
  // on every path.
  VkResult r = vkBeginCommandBuffer(cb, &bi);
  const char* step = "vkBeginCommandBuffer";
  if (r == VK_SUCCESS) {
    record(cb);
    r = vkEndCommandBuffer(cb);
    step = "vkEndCommandBuffer";
  }
  if (r == VK_SUCCESS) {
    VkSubmitInfo si{VK_STRUCTURE_TYPE_SUBMIT_INFO};
    si.commandBufferCount = 1;
    si.pCommandBuffers = &cb;
    r = vkQueueSubmit(queue_, 1, &si, VK_NULL_HANDLE);
    step = "vkQueueSubmit";
    if (r == VK_SUCCESS) {
      r = vkQueueWaitIdle(queue_);  // VK_ERROR_DEVICE_LOST arrives here
      step = "vkQueueWaitIdle";
    }
  }
  vkFreeCommandBuffers(device_, pool_, 1, &cb);
  WTEX_VK(r, step);
  return ok_status();
}

Context::~Context() {
  if (!owns_device_) {
    // The application's device: only what the context made goes, once the
    // queue has finished the work that used it.
    if (queue_) vkQueueWaitIdle(queue_);
    if (pool_) vkDestroyCommandPool(device_, pool_, nullptr);
    return;
  }
  if (device_) {
    vkDeviceWaitIdle(device_);
    if (pool_) vkDestroyCommandPool(device_, pool_, nullptr);
    vkDestroyDevice(device_, nullptr);
  }
  if (messenger_) {
    auto destroy = reinterpret_cast<PFN_vkDestroyDebugUtilsMessengerEXT>(
        vkGetInstanceProcAddr(instance_, "vkDestroyDebugUtilsMessengerEXT"));
    if (destroy) destroy(instance_, messenger_, nullptr);
  }
  if (instance_) vkDestroyInstance(instance_, nullptr);
}

void Context::count_device_memory(int64_t delta) const {
  const uint64_t now = memory_live_.fetch_add(uint64_t(delta)) + uint64_t(delta);  // wraps back for a free
  uint64_t peak = memory_peak_.load();
  while (now > peak && !memory_peak_.compare_exchange_weak(peak, now)) {
  }
}

}  // namespace wtex::runtime
