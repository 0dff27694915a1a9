// VK_LAYER_WTEX_fault_injection: a test-only Vulkan layer that makes one
// chosen call fail, so the runtime's real error paths run on a driver
// (lavapipe) that never fails on its own. Loaded by the loader through
// VK_ADD_LAYER_PATH + VK_INSTANCE_LAYERS (fault_layer.h); production code has
// no hook. Env layers sit between the application and the layers it enables,
// so a faked failure never reaches the validation layer below, which keeps
// checking every call that does go through.
//
// Configuration, read at vkCreateInstance:
//   WTEX_FAULT_CALL    the call to fail (kFaultableCalls below)
//   WTEX_FAULT_AFTER   successful calls of it before the fault (default 0)
//   WTEX_FAULT_RESULT  VK_ERROR_OUT_OF_DEVICE_MEMORY (default), VK_ERROR_OUT_OF_HOST_MEMORY,
//                      VK_ERROR_DEVICE_LOST or VK_ERROR_MEMORY_MAP_FAILED
//   WTEX_FAULT_REPORT  file the layer appends to: "injected CALL N RESULT" when
//                      it fires, "count CALL N" for each call at vkDestroyDevice,
//                      "destroyed device"/"destroyed instance" when torn down
// A device-lost fault is sticky, as on a real GPU: every later submit, wait,
// query read and map on that device returns VK_ERROR_DEVICE_LOST. Waits still
// call the driver first, so nothing the application then frees is in flight.
#include <atomic>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <map>
#include <mutex>
#include <string>

#include <vulkan/vk_layer.h>
#include <vulkan/vulkan.h>

#define WTEX_LAYER_EXPORT extern "C" __attribute__((visibility("default")))

namespace {

constexpr const char* kFaultableCalls[] = {"vkAllocateMemory", "vkCreateBuffer",  "vkCreateImage",
                                           "vkMapMemory",      "vkQueueSubmit",   "vkQueueWaitIdle",
                                           "vkWaitForFences",  "vkDeviceWaitIdle", "vkGetQueryPoolResults"};
constexpr int kCallCount = sizeof(kFaultableCalls) / sizeof(kFaultableCalls[0]);

struct Config {
  std::string call;
  long after = 0;
  VkResult result = VK_ERROR_OUT_OF_DEVICE_MEMORY;
  std::string result_name = "VK_ERROR_OUT_OF_DEVICE_MEMORY";
  std::string report;
};

struct DeviceData {
  PFN_vkGetDeviceProcAddr gdpa = nullptr;
  PFN_vkDestroyDevice destroy = nullptr;
  PFN_vkAllocateMemory allocate_memory = nullptr;
  PFN_vkCreateBuffer create_buffer = nullptr;
  PFN_vkCreateImage create_image = nullptr;
  PFN_vkMapMemory map_memory = nullptr;
  PFN_vkQueueSubmit queue_submit = nullptr;
  PFN_vkQueueWaitIdle queue_wait_idle = nullptr;
  PFN_vkWaitForFences wait_for_fences = nullptr;
  PFN_vkDeviceWaitIdle device_wait_idle = nullptr;
  PFN_vkGetQueryPoolResults get_query_pool_results = nullptr;
  bool lost = false;
  long calls[kCallCount] = {};
};

struct InstanceData {
  PFN_vkGetInstanceProcAddr gipa = nullptr;
  PFN_vkDestroyInstance destroy = nullptr;
};

std::mutex g_mutex;
Config g_config;
bool g_fired = false;
std::map<void*, InstanceData> g_instances;  // by dispatch key
std::map<void*, DeviceData> g_devices;      // by dispatch key (a queue shares its device's)

void* key(const void* dispatchable) { return *static_cast<void* const*>(dispatchable); }

void report(const std::string& line) {
  if (g_config.report.empty()) return;
  if (FILE* f = std::fopen(g_config.report.c_str(), "a")) {
    std::fprintf(f, "%s\n", line.c_str());
    std::fclose(f);
  }
}

bool parse_result(const char* name, VkResult* out) {
  static const std::pair<const char*, VkResult> kResults[] = {
      {"VK_ERROR_OUT_OF_DEVICE_MEMORY", VK_ERROR_OUT_OF_DEVICE_MEMORY},
      {"VK_ERROR_OUT_OF_HOST_MEMORY", VK_ERROR_OUT_OF_HOST_MEMORY},
      {"VK_ERROR_DEVICE_LOST", VK_ERROR_DEVICE_LOST},
      {"VK_ERROR_MEMORY_MAP_FAILED", VK_ERROR_MEMORY_MAP_FAILED}};
  for (const auto& [n, r] : kResults)
    if (std::strcmp(n, name) == 0) {
      *out = r;
      return true;
    }
  return false;
}

// Reads the environment; an unknown call or result is reported and injects
// nothing, so a typo in a test shows up as "no fault fired", never silently.
void load_config() {
  g_config = Config{};
  g_fired = false;
  if (const char* r = std::getenv("WTEX_FAULT_REPORT")) g_config.report = r;
  if (const char* c = std::getenv("WTEX_FAULT_CALL")) {
    bool known = false;
    for (const char* n : kFaultableCalls) known = known || std::strcmp(n, c) == 0;
    if (known) g_config.call = c;
    else report(std::string("config-error unknown WTEX_FAULT_CALL ") + c);
  }
  if (const char* a = std::getenv("WTEX_FAULT_AFTER")) g_config.after = std::strtol(a, nullptr, 10);
  if (const char* r = std::getenv("WTEX_FAULT_RESULT")) {
    if (parse_result(r, &g_config.result)) g_config.result_name = r;
    else {
      report(std::string("config-error unknown WTEX_FAULT_RESULT ") + r);
      g_config.call.clear();
    }
  }
}

int call_index(const char* name) {
  for (int i = 0; i < kCallCount; ++i)
    if (std::strcmp(kFaultableCalls[i], name) == 0) return i;
  return -1;
}

// Counts one call of `name` on `d` and says whether it must fail (and with
// what). Called with g_mutex held.
bool should_fail(DeviceData& d, const char* name, VkResult* result) {
  const int i = call_index(name);
  const long n = d.calls[i]++;
  if (!g_fired && g_config.call == name && n == g_config.after) {
    g_fired = true;
    *result = g_config.result;
    if (g_config.result == VK_ERROR_DEVICE_LOST) d.lost = true;
    report("injected " + std::string(name) + " " + std::to_string(n) + " " + g_config.result_name);
    return true;
  }
  return false;
}

DeviceData& device_of(const void* dispatchable) { return g_devices.at(key(dispatchable)); }

// ---- intercepted device calls ----------------------------------------------

VKAPI_ATTR VkResult VKAPI_CALL AllocateMemory(VkDevice device, const VkMemoryAllocateInfo* info,
                                              const VkAllocationCallbacks* alloc, VkDeviceMemory* mem) {
  PFN_vkAllocateMemory next;
  {
    std::lock_guard<std::mutex> lock(g_mutex);
    DeviceData& d = device_of(device);
    VkResult r;
    // A failed call's output is undefined; drivers leave a null handle, and
    // so does the layer (code that frees what it got back must not free a
    // stale handle because of the layer).
    if (should_fail(d, "vkAllocateMemory", &r)) {
      *mem = VK_NULL_HANDLE;
      return r;
    }
    next = d.allocate_memory;
  }
  return next(device, info, alloc, mem);
}

VKAPI_ATTR VkResult VKAPI_CALL CreateBuffer(VkDevice device, const VkBufferCreateInfo* info,
                                            const VkAllocationCallbacks* alloc, VkBuffer* buffer) {
  PFN_vkCreateBuffer next;
  {
    std::lock_guard<std::mutex> lock(g_mutex);
    DeviceData& d = device_of(device);
    VkResult r;
    if (should_fail(d, "vkCreateBuffer", &r)) {
      *buffer = VK_NULL_HANDLE;  // as for vkAllocateMemory
      return r;
    }
    next = d.create_buffer;
  }
  return next(device, info, alloc, buffer);
}

VKAPI_ATTR VkResult VKAPI_CALL CreateImage(VkDevice device, const VkImageCreateInfo* info,
                                           const VkAllocationCallbacks* alloc, VkImage* image) {
  PFN_vkCreateImage next;
  {
    std::lock_guard<std::mutex> lock(g_mutex);
    DeviceData& d = device_of(device);
    VkResult r;
    if (should_fail(d, "vkCreateImage", &r)) {
      *image = VK_NULL_HANDLE;  // as for vkAllocateMemory
      return r;
    }
    next = d.create_image;
  }
  return next(device, info, alloc, image);
}

VKAPI_ATTR VkResult VKAPI_CALL MapMemory(VkDevice device, VkDeviceMemory mem, VkDeviceSize offset, VkDeviceSize size,
                                         VkMemoryMapFlags flags, void** data) {
  PFN_vkMapMemory next;
  {
    std::lock_guard<std::mutex> lock(g_mutex);
    DeviceData& d = device_of(device);
    VkResult r;
    if (should_fail(d, "vkMapMemory", &r)) return r;
    if (d.lost) return VK_ERROR_DEVICE_LOST;
    next = d.map_memory;
  }
  return next(device, mem, offset, size, flags, data);
}

VKAPI_ATTR VkResult VKAPI_CALL QueueSubmit(VkQueue queue, uint32_t count, const VkSubmitInfo* submits,
                                           VkFence fence) {
  PFN_vkQueueSubmit next;
  {
    std::lock_guard<std::mutex> lock(g_mutex);
    DeviceData& d = device_of(queue);
    VkResult r;
    if (should_fail(d, "vkQueueSubmit", &r)) return r;  // nothing reaches the driver
    if (d.lost) return VK_ERROR_DEVICE_LOST;
    next = d.queue_submit;
  }
  return next(queue, count, submits, fence);
}

// The waits run the driver's wait first, then report the loss: the work is
// really finished, so the application may free what it used.
VKAPI_ATTR VkResult VKAPI_CALL QueueWaitIdle(VkQueue queue) {
  PFN_vkQueueWaitIdle next;
  {
    std::lock_guard<std::mutex> lock(g_mutex);
    next = device_of(queue).queue_wait_idle;
  }
  const VkResult real = next(queue);
  std::lock_guard<std::mutex> lock(g_mutex);
  DeviceData& d = device_of(queue);
  VkResult r;
  if (should_fail(d, "vkQueueWaitIdle", &r)) return r;
  return d.lost ? VK_ERROR_DEVICE_LOST : real;
}

VKAPI_ATTR VkResult VKAPI_CALL WaitForFences(VkDevice device, uint32_t count, const VkFence* fences, VkBool32 all,
                                             uint64_t timeout) {
  PFN_vkWaitForFences next;
  {
    std::lock_guard<std::mutex> lock(g_mutex);
    next = device_of(device).wait_for_fences;
  }
  const VkResult real = next(device, count, fences, all, timeout);
  std::lock_guard<std::mutex> lock(g_mutex);
  DeviceData& d = device_of(device);
  VkResult r;
  if (should_fail(d, "vkWaitForFences", &r)) return r;
  return d.lost ? VK_ERROR_DEVICE_LOST : real;
}

VKAPI_ATTR VkResult VKAPI_CALL DeviceWaitIdle(VkDevice device) {
  PFN_vkDeviceWaitIdle next;
  {
    std::lock_guard<std::mutex> lock(g_mutex);
    next = device_of(device).device_wait_idle;
  }
  const VkResult real = next(device);
  std::lock_guard<std::mutex> lock(g_mutex);
  DeviceData& d = device_of(device);
  VkResult r;
  if (should_fail(d, "vkDeviceWaitIdle", &r)) return r;
  return d.lost ? VK_ERROR_DEVICE_LOST : real;
}

VKAPI_ATTR VkResult VKAPI_CALL GetQueryPoolResults(VkDevice device, VkQueryPool pool, uint32_t first, uint32_t count,
                                                   size_t size, void* data, VkDeviceSize stride,
                                                   VkQueryResultFlags flags) {
  PFN_vkGetQueryPoolResults next;
  {
    std::lock_guard<std::mutex> lock(g_mutex);
    DeviceData& d = device_of(device);
    VkResult r;
    if (should_fail(d, "vkGetQueryPoolResults", &r)) return r;
    // A lost device never finishes the queries: a WAIT read must not block.
    if (d.lost) return VK_ERROR_DEVICE_LOST;
    next = d.get_query_pool_results;
  }
  return next(device, pool, first, count, size, data, stride, flags);
}

VKAPI_ATTR void VKAPI_CALL DestroyDevice(VkDevice device, const VkAllocationCallbacks* alloc) {
  PFN_vkDestroyDevice next;
  {
    std::lock_guard<std::mutex> lock(g_mutex);
    auto it = g_devices.find(key(device));
    if (it == g_devices.end()) return;
    for (int i = 0; i < kCallCount; ++i)
      report("count " + std::string(kFaultableCalls[i]) + " " + std::to_string(it->second.calls[i]));
    next = it->second.destroy;
    g_devices.erase(it);
  }
  next(device, alloc);
  std::lock_guard<std::mutex> lock(g_mutex);
  report("destroyed device");
}

// ---- instance and device creation --------------------------------------------

VKAPI_ATTR VkResult VKAPI_CALL CreateInstance(const VkInstanceCreateInfo* info, const VkAllocationCallbacks* alloc,
                                              VkInstance* instance) {
  auto* chain = static_cast<VkLayerInstanceCreateInfo*>(const_cast<void*>(info->pNext));
  while (chain && !(chain->sType == VK_STRUCTURE_TYPE_LOADER_INSTANCE_CREATE_INFO && chain->function == VK_LAYER_LINK_INFO))
    chain = static_cast<VkLayerInstanceCreateInfo*>(const_cast<void*>(chain->pNext));
  if (!chain) return VK_ERROR_INITIALIZATION_FAILED;
  PFN_vkGetInstanceProcAddr next_gipa = chain->u.pLayerInfo->pfnNextGetInstanceProcAddr;
  chain->u.pLayerInfo = chain->u.pLayerInfo->pNext;  // the next layer sees its own link
  auto create = reinterpret_cast<PFN_vkCreateInstance>(next_gipa(VK_NULL_HANDLE, "vkCreateInstance"));
  const VkResult r = create(info, alloc, instance);
  if (r != VK_SUCCESS) return r;
  std::lock_guard<std::mutex> lock(g_mutex);
  load_config();
  InstanceData data;
  data.gipa = next_gipa;
  data.destroy = reinterpret_cast<PFN_vkDestroyInstance>(next_gipa(*instance, "vkDestroyInstance"));
  g_instances[key(*instance)] = data;
  return VK_SUCCESS;
}

VKAPI_ATTR void VKAPI_CALL DestroyInstance(VkInstance instance, const VkAllocationCallbacks* alloc) {
  PFN_vkDestroyInstance next;
  {
    std::lock_guard<std::mutex> lock(g_mutex);
    auto it = g_instances.find(key(instance));
    if (it == g_instances.end()) return;
    next = it->second.destroy;
    g_instances.erase(it);
  }
  next(instance, alloc);
  std::lock_guard<std::mutex> lock(g_mutex);
  report("destroyed instance");
}

VKAPI_ATTR VkResult VKAPI_CALL CreateDevice(VkPhysicalDevice physical, const VkDeviceCreateInfo* info,
                                            const VkAllocationCallbacks* alloc, VkDevice* device) {
  auto* chain = static_cast<VkLayerDeviceCreateInfo*>(const_cast<void*>(info->pNext));
  while (chain && !(chain->sType == VK_STRUCTURE_TYPE_LOADER_DEVICE_CREATE_INFO && chain->function == VK_LAYER_LINK_INFO))
    chain = static_cast<VkLayerDeviceCreateInfo*>(const_cast<void*>(chain->pNext));
  if (!chain) return VK_ERROR_INITIALIZATION_FAILED;
  PFN_vkGetInstanceProcAddr next_gipa = chain->u.pLayerInfo->pfnNextGetInstanceProcAddr;
  PFN_vkGetDeviceProcAddr next_gdpa = chain->u.pLayerInfo->pfnNextGetDeviceProcAddr;
  chain->u.pLayerInfo = chain->u.pLayerInfo->pNext;
  // vkCreateDevice is looked up with a null instance, which the loader's
  // terminator and every layer accept for global-level creation calls.
  auto create = reinterpret_cast<PFN_vkCreateDevice>(next_gipa(VK_NULL_HANDLE, "vkCreateDevice"));
  const VkResult r = create(physical, info, alloc, device);
  if (r != VK_SUCCESS) return r;
  DeviceData d;
  d.gdpa = next_gdpa;
#define WTEX_NEXT(member, name) d.member = reinterpret_cast<PFN_##name>(next_gdpa(*device, #name))
  WTEX_NEXT(destroy, vkDestroyDevice);
  WTEX_NEXT(allocate_memory, vkAllocateMemory);
  WTEX_NEXT(create_buffer, vkCreateBuffer);
  WTEX_NEXT(create_image, vkCreateImage);
  WTEX_NEXT(map_memory, vkMapMemory);
  WTEX_NEXT(queue_submit, vkQueueSubmit);
  WTEX_NEXT(queue_wait_idle, vkQueueWaitIdle);
  WTEX_NEXT(wait_for_fences, vkWaitForFences);
  WTEX_NEXT(device_wait_idle, vkDeviceWaitIdle);
  WTEX_NEXT(get_query_pool_results, vkGetQueryPoolResults);
#undef WTEX_NEXT
  std::lock_guard<std::mutex> lock(g_mutex);
  g_devices[key(*device)] = d;
  return VK_SUCCESS;
}

PFN_vkVoidFunction device_intercept(const char* name) {
#define WTEX_HOOK(fn) \
  if (std::strcmp(name, "vk" #fn) == 0) return reinterpret_cast<PFN_vkVoidFunction>(&fn)
  WTEX_HOOK(AllocateMemory);
  WTEX_HOOK(CreateBuffer);
  WTEX_HOOK(CreateImage);
  WTEX_HOOK(MapMemory);
  WTEX_HOOK(QueueSubmit);
  WTEX_HOOK(QueueWaitIdle);
  WTEX_HOOK(WaitForFences);
  WTEX_HOOK(DeviceWaitIdle);
  WTEX_HOOK(GetQueryPoolResults);
  WTEX_HOOK(DestroyDevice);
#undef WTEX_HOOK
  return nullptr;
}

// The lookups themselves have internal names: an exported vkGetInstanceProcAddr
// taken by address inside this library would resolve to the loader's (loaded
// first, so it wins symbol lookup), and the chain would loop back to the top.
PFN_vkVoidFunction VKAPI_CALL layer_device_proc_addr(VkDevice device, const char* name);

PFN_vkVoidFunction VKAPI_CALL layer_instance_proc_addr(VkInstance instance, const char* name) {
  if (std::strcmp(name, "vkGetInstanceProcAddr") == 0) return reinterpret_cast<PFN_vkVoidFunction>(&layer_instance_proc_addr);
  if (std::strcmp(name, "vkGetDeviceProcAddr") == 0) return reinterpret_cast<PFN_vkVoidFunction>(&layer_device_proc_addr);
  if (std::strcmp(name, "vkCreateInstance") == 0) return reinterpret_cast<PFN_vkVoidFunction>(&CreateInstance);
  if (std::strcmp(name, "vkDestroyInstance") == 0) return reinterpret_cast<PFN_vkVoidFunction>(&DestroyInstance);
  if (std::strcmp(name, "vkCreateDevice") == 0) return reinterpret_cast<PFN_vkVoidFunction>(&CreateDevice);
  if (PFN_vkVoidFunction f = device_intercept(name)) return f;
  if (instance == VK_NULL_HANDLE) return nullptr;
  PFN_vkGetInstanceProcAddr next;
  {
    std::lock_guard<std::mutex> lock(g_mutex);
    auto it = g_instances.find(key(instance));
    if (it == g_instances.end()) return nullptr;
    next = it->second.gipa;
  }
  return next(instance, name);
}

PFN_vkVoidFunction VKAPI_CALL layer_device_proc_addr(VkDevice device, const char* name) {
  if (std::strcmp(name, "vkGetDeviceProcAddr") == 0) return reinterpret_cast<PFN_vkVoidFunction>(&layer_device_proc_addr);
  if (PFN_vkVoidFunction f = device_intercept(name)) return f;
  PFN_vkGetDeviceProcAddr next;
  {
    std::lock_guard<std::mutex> lock(g_mutex);
    auto it = g_devices.find(key(device));
    if (it == g_devices.end()) return nullptr;
    next = it->second.gdpa;
  }
  return next(device, name);
}

}  // namespace

WTEX_LAYER_EXPORT VKAPI_ATTR PFN_vkVoidFunction VKAPI_CALL vkGetInstanceProcAddr(VkInstance instance,
                                                                                 const char* name) {
  return layer_instance_proc_addr(instance, name);
}

WTEX_LAYER_EXPORT VKAPI_ATTR PFN_vkVoidFunction VKAPI_CALL vkGetDeviceProcAddr(VkDevice device, const char* name) {
  return layer_device_proc_addr(device, name);
}

WTEX_LAYER_EXPORT VKAPI_ATTR VkResult VKAPI_CALL
vkNegotiateLoaderLayerInterfaceVersion(VkNegotiateLayerInterface* version) {
  if (!version || version->sType != LAYER_NEGOTIATE_INTERFACE_STRUCT) return VK_ERROR_INITIALIZATION_FAILED;
  if (version->loaderLayerInterfaceVersion > 2) version->loaderLayerInterfaceVersion = 2;
  version->pfnGetInstanceProcAddr = &layer_instance_proc_addr;
  version->pfnGetDeviceProcAddr = &layer_device_proc_addr;
  version->pfnGetPhysicalDeviceProcAddr = nullptr;
  return VK_SUCCESS;
}
