// The Vulkan instance (with validation and a counting debug messenger), the
// chosen physical device and the logical device with one graphics+compute
// queue. Small pieces: each create_* does one job.
#pragma once

#include <atomic>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "runtime/vk_handle.h"

namespace wtex::runtime {

struct ContextOptions {
  bool validation = false;  // VK_LAYER_KHRONOS_validation + debug messenger
  std::string device;       // "" = prefer discrete, then integrated, virtual, CPU; else a name substring or an index
  bool print_messages = true;  // validation messages to stderr
  // Extra extensions a presenter needs (the window: the surface extensions
  // GLFW names, and VK_KHR_swapchain); headless leaves them empty.
  std::vector<std::string> instance_extensions;
  std::vector<std::string> device_extensions;
};

// Counts the WARNING/ERROR messages of VALIDATION/PERFORMANCE type (the
// faults a test fails on); INFO/VERBOSE chatter is ignored.
struct MessageCounter {
  std::atomic<uint32_t> faults{0};
  bool print = true;
};

struct DeviceInfo {
  uint32_t index = 0;
  std::string name;
  VkPhysicalDeviceType type = VK_PHYSICAL_DEVICE_TYPE_OTHER;
};

// Rank of a device type for the default choice (higher is preferred).
int device_type_rank(VkPhysicalDeviceType type);
// Picks from `devices` by `request` ("" = best rank, digits = index, else
// the first whose name contains the text). NotFound names what was asked.
Result<uint32_t> choose_device(const std::vector<DeviceInfo>& devices, const std::string& request);

// An application's own Vulkan objects for the runtime to work on
// (Context::adopt): created by the application with an instance of API
// version 1.1 or later, and a queue of a graphics + compute family.
struct ExternalDevice {
  VkInstance instance = VK_NULL_HANDLE;
  VkPhysicalDevice physical = VK_NULL_HANDLE;
  VkDevice device = VK_NULL_HANDLE;
  VkQueue queue = VK_NULL_HANDLE;
  uint32_t queue_family = 0;
};

class Context {
 public:
  static Result<std::unique_ptr<Context>> create(const ContextOptions& options);
  // A context on the application's objects (runtime/vk_context_external.cpp):
  // it creates only its command pool and destroys only that; the application
  // destroys the device and instance after the context. No validation
  // messenger of its own (validation_faults() stays 0: the application's
  // messenger sees the runtime's calls) and no debug names.
  static Result<std::unique_ptr<Context>> adopt(const ExternalDevice& external);
  ~Context();
  Context(const Context&) = delete;
  Context& operator=(const Context&) = delete;

  VkInstance instance() const { return instance_; }
  VkPhysicalDevice physical() const { return physical_; }
  VkDevice device() const { return device_; }
  VkQueue queue() const { return queue_; }
  uint32_t queue_family() const { return queue_family_; }
  VkCommandPool command_pool() const { return pool_; }
  const VkPhysicalDeviceProperties& properties() const { return props_; }
  // The most bytes one storage-buffer binding may cover
  // (maxStorageBufferRange: 128 MiB on lavapipe); larger data is split
  // across bindings (runtime/entry_chunks.h) or refused.
  uint64_t max_binding_bytes() const { return props_.limits.maxStorageBufferRange; }
  const std::string& device_name() const { return name_; }
  uint32_t validation_faults() const { return counter_->faults.load(); }
  bool validation_enabled() const { return validation_; }
  // Nanoseconds per timestamp tick; 0 when the queue has no timestamps.
  double timestamp_period_ns() const { return timestamp_ns_; }

  // Device memory the runtime holds (vkAllocateMemory less vkFreeMemory,
  // staging buffers included while they live) and the most it held at
  // once: the benchmarks' device-memory figures. allocate() counts.
  uint64_t device_memory_bytes() const { return memory_live_.load(); }
  uint64_t peak_device_memory_bytes() const { return memory_peak_.load(); }
  void count_device_memory(int64_t delta) const;

  // Records with `record`, submits, waits for the queue to finish.
  Status submit_and_wait(const std::function<void(VkCommandBuffer)>& record) const;

  // Gives a Vulkan object of this device (or of its instance) a name that
  // validation messages quote (VK_EXT_debug_utils); does nothing where the
  // instance has no debug utils. runtime/vk_object.h names every object
  // the runtime creates through this.
  void name_object(VkObjectType type, uint64_t handle, const std::string& name) const;
  bool names_objects() const { return set_object_name_ != nullptr; }

 private:
  Context() = default;
  Status create_instance(const ContextOptions& o);
  Status pick_physical(const std::string& request);
  Status create_device(const std::vector<std::string>& extensions);
  void name_own_objects() const;

  Status create_command_pool();

  std::unique_ptr<MessageCounter> counter_ = std::make_unique<MessageCounter>();
  mutable std::atomic<uint64_t> memory_live_{0}, memory_peak_{0};
  bool validation_ = false;
  bool owns_device_ = true;  // false: adopted, the application's instance and device
  VkInstance instance_ = VK_NULL_HANDLE;
  VkDebugUtilsMessengerEXT messenger_ = VK_NULL_HANDLE;
  VkPhysicalDevice physical_ = VK_NULL_HANDLE;
  VkPhysicalDeviceProperties props_{};
  std::string name_;
  uint32_t queue_family_ = 0;
  VkDevice device_ = VK_NULL_HANDLE;
  VkQueue queue_ = VK_NULL_HANDLE;
  VkCommandPool pool_ = VK_NULL_HANDLE;
  double timestamp_ns_ = 0;
  PFN_vkSetDebugUtilsObjectNameEXT set_object_name_ = nullptr;
};

}  // namespace wtex::runtime
