// Move-only RAII owner of one Vulkan handle and the call that destroys it.
#pragma once

#include <functional>
#include <string>
#include <utility>

#include <vulkan/vulkan.h>

#include "common/core/result.h"

namespace wtex::runtime {

template <typename H>
class VkOwner {
 public:
  VkOwner() = default;
  VkOwner(H h, std::function<void(H)> destroy) : h_(h), destroy_(std::move(destroy)) {}
  VkOwner(VkOwner&& o) noexcept : h_(std::exchange(o.h_, VK_NULL_HANDLE)), destroy_(std::move(o.destroy_)) {}
  VkOwner& operator=(VkOwner&& o) noexcept {
    if (this != &o) {
      reset();
      h_ = std::exchange(o.h_, VK_NULL_HANDLE);
      destroy_ = std::move(o.destroy_);
    }
    return *this;
  }
  VkOwner(const VkOwner&) = delete;
  VkOwner& operator=(const VkOwner&) = delete;
  ~VkOwner() { reset(); }
  void reset() {
    if (h_ != VK_NULL_HANDLE && destroy_) destroy_(h_);
    h_ = VK_NULL_HANDLE;
  }
  H get() const { return h_; }
  operator H() const { return h_; }  // NOLINT: passes straight into vk* calls

 private:
  H h_ = VK_NULL_HANDLE;
  std::function<void(H)> destroy_;
};

// Error for a failed vk* call: names the call and the VkResult.
Error vk_error(VkResult r, const std::string& what);

}  // namespace wtex::runtime

// Return a wtex::Error from the enclosing function when a vk* call fails.
#define WTEX_VK(call, what)                                              \
  do {                                                                   \
    const VkResult wtex_vk_r_ = (call);                                  \
    if (wtex_vk_r_ != VK_SUCCESS) return ::wtex::runtime::vk_error(wtex_vk_r_, what); \
  } while (0)
