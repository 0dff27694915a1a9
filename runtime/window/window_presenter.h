// The window presenter: the other side of the Presenter seam from
// HeadlessPresenter. It owns the surface, the swapchain (recreated on resize
// and after OUT_OF_DATE / SUBOPTIMAL), the overlay render pass and the Dear
// ImGui Vulkan backend. A frame blits the Viewer's offscreen target (or an
// uploaded CPU image such as the error heat map) into the swapchain image
// (aspect kept, the rest cleared), optionally copies it for a screenshot,
// draws the ImGui overlay on top and presents. The blit converts linear
// float to the sRGB swapchain format, as the headless PNG writer does.
#pragma once

#include <filesystem>
#include <memory>
#include <optional>
#include <vector>

#include "runtime/presenter.h"
#include "runtime/vk_resources.h"

struct GLFWwindow;

namespace wtex::runtime::window {

struct PresenterOptions {
  bool vsync = true;  // FIFO; off: MAILBOX, else IMMEDIATE, else FIFO (reported by present_mode_name)
};

struct ScreenshotRequest {
  std::filesystem::path path;
  bool overlay = false;  // copy after the ImGui pass instead of before it
};

class WindowPresenter : public Presenter {
 public:
  // `ctx` must have been created with the instance extensions GLFW names and
  // VK_KHR_swapchain (window_context_options) and must outlive the presenter.
  static Result<std::unique_ptr<WindowPresenter>> create(const Context& ctx, GLFWwindow* window,
                                                         const PresenterOptions& options);
  ~WindowPresenter() override;

  // Matches the swapchain to the framebuffer. False while the window is
  // minimized (zero-size framebuffer): skip the frame.
  Result<bool> prepare();
  uint32_t width() const { return extent_w_; }
  uint32_t height() const { return extent_h_; }
  const char* present_mode_name() const;
  uint32_t swapchain_recreations() const { return recreations_; }

  // One frame from a GPU image in GENERAL layout (the Viewer's target). The
  // ImGui draw data of the current ImGui frame, if any, goes on top. Returns
  // false when the frame was dropped (swapchain out of date; recreated).
  Result<bool> present_image(const Image& source, const std::optional<ScreenshotRequest>& shot);
  // The seam: a CPU frame (linear RGB) is uploaded, then shown the same way.
  Status present(const ImageF& frame, uint32_t index) override;
  Result<bool> present_cpu(const ImageF& frame, const std::optional<ScreenshotRequest>& shot);

 private:
  WindowPresenter(const Context& ctx, GLFWwindow* w) : ctx_(ctx), window_(w) {}
  Status create_surface();
  Status choose_format();
  Status create_render_pass();
  Status create_swapchain();
  void destroy_swapchain_views();
  Status init_imgui();
  Status record_and_submit(uint32_t image_index, const Image& source, const std::optional<ScreenshotRequest>& shot);
  Status write_screenshot(const ScreenshotRequest& shot);

  const Context& ctx_;
  GLFWwindow* window_;
  PresenterOptions options_;
  VkSurfaceKHR surface_ = VK_NULL_HANDLE;
  VkSurfaceFormatKHR format_{};
  VkPresentModeKHR present_mode_ = VK_PRESENT_MODE_FIFO_KHR;
  VkSwapchainKHR swapchain_ = VK_NULL_HANDLE;
  uint32_t extent_w_ = 0, extent_h_ = 0, min_images_ = 2;
  std::vector<VkImage> images_;
  std::vector<VkImageView> views_;
  std::vector<VkFramebuffer> framebuffers_;
  std::vector<VkSemaphore> rendered_;  // one per swapchain image: presentation may still hold the previous one
  VkRenderPass pass_ = VK_NULL_HANDLE;
  VkDescriptorPool imgui_pool_ = VK_NULL_HANDLE;
  bool imgui_ready_ = false;
  VkCommandBuffer cb_ = VK_NULL_HANDLE;
  VkSemaphore acquired_ = VK_NULL_HANDLE;
  VkFence in_flight_ = VK_NULL_HANDLE;
  bool stale_ = false;  // recreate before the next frame
  uint32_t recreations_ = 0;
  Buffer readback_;
  std::optional<Image> upload_;  // the CPU frame's GPU copy
};

// ContextOptions for a window: the instance extensions GLFW needs and
// VK_KHR_swapchain. Unsupported when GLFW finds no Vulkan loader.
Status add_window_extensions(ContextOptions& options);

}  // namespace wtex::runtime::window
