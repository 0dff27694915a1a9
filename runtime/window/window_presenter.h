// The window presenter: the other side of the Presenter seam from
// HeadlessPresenter. It owns the surface, the swapchain (recreated on resize
// and after OUT_OF_DATE / SUBOPTIMAL), the overlay render pass and the Dear
// ImGui Vulkan backend, all made once for the window: the containers the
// window opens one after another are drawn on the same Context and shown
// through the same presenter. A frame blits the Viewer's offscreen target
// (or an uploaded CPU image such as the error heat map) into the swapchain
// image (aspect kept, the rest cleared), optionally copies it for a
// screenshot, draws the ImGui overlay on top and presents. The blit
// converts linear float to the sRGB swapchain format, as the headless PNG
// writer does.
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
  // VK_KHR_swapchain (add_window_extensions) and must outlive the presenter.
  static Result<std::unique_ptr<WindowPresenter>> create(const Context& ctx, GLFWwindow* window,
                                                         const PresenterOptions& options);
  ~WindowPresenter() override;

  // Matches the swapchain to the framebuffer. False while the window is
  // minimized (zero-size framebuffer): skip the frame.
  Result<bool> begin_frame() override;
  uint32_t width() const { return extent_w_; }
  uint32_t height() const { return extent_h_; }
  const char* present_mode_name() const;
  uint32_t swapchain_recreations() const { return recreations_; }
  // The next present() also copies its frame into a PNG.
  void set_screenshot(const std::optional<ScreenshotRequest>& shot) { shot_ = shot; }

  // One frame: the viewer's target (GENERAL layout) blitted, or a CPU frame
  // (linear RGB) uploaded and shown the same way. The ImGui draw data of the
  // current ImGui frame, if any, goes on top. Returns false when the frame
  // was dropped (swapchain out of date; recreated).
  Result<bool> present(const Frame& frame) override;
  // Waits until the last presented frame has left the GPU (before the
  // images it read are destroyed).
  Status wait_idle() const;

 private:
  WindowPresenter(const Context& ctx, GLFWwindow* w) : ctx_(ctx), window_(w) {}
  Status create_surface();
  Status create_sync();
  Status choose_format();
  Status create_render_pass();
  Status create_swapchain();
  Status create_swapchain_views(uint32_t width, uint32_t height);
  void destroy_swapchain_views();
  Status init_imgui();
  Result<bool> present_image(const Image& source);
  Result<bool> present_cpu(const ImageF& frame);
  Status record_and_submit(uint32_t image_index, const Image& source, const std::optional<ScreenshotRequest>& shot);
  // Where the swapchain image stands between the steps of one frame.
  struct ImageState {
    VkImageLayout layout;
    VkAccessFlags access;
    VkPipelineStageFlags stage;
  };
  // The source blitted into swapchain image `dst` (aspect kept).
  void record_blit(VkCommandBuffer cb, VkImage dst, const Image& src) const;
  // The part of the source image the frame holds (its top-left corner; 0:
  // the whole image), set per frame by present().
  uint32_t source_w_ = 0, source_h_ = 0;
  // `dst` copied into the screenshot read-back buffer.
  void record_screenshot_copy(VkCommandBuffer cb, VkImage dst, ImageState& state) const;
  // The ImGui overlay drawn over swapchain image `index`.
  Status record_overlay(VkCommandBuffer cb, uint32_t index, ImageState& state) const;
  Status write_screenshot(const ScreenshotRequest& shot);

  const Context& ctx_;
  GLFWwindow* window_;
  PresenterOptions options_;
  VkOwner<VkSurfaceKHR> surface_;
  VkSurfaceFormatKHR format_{};
  VkPresentModeKHR present_mode_ = VK_PRESENT_MODE_FIFO_KHR;
  VkOwner<VkSwapchainKHR> swapchain_;
  uint32_t extent_w_ = 0, extent_h_ = 0, min_images_ = 2;
  std::vector<VkImage> images_;  // the swapchain's own
  std::vector<VkOwner<VkImageView>> views_;
  std::vector<VkOwner<VkFramebuffer>> framebuffers_;
  std::vector<VkOwner<VkSemaphore>> rendered_;  // one per swapchain image: presentation may still hold the previous one
  VkOwner<VkRenderPass> pass_;
  VkOwner<VkDescriptorPool> imgui_pool_;
  bool imgui_ready_ = false;
  VkOwner<VkCommandBuffer> cb_;
  VkOwner<VkSemaphore> acquired_;
  VkOwner<VkFence> in_flight_;
  bool stale_ = false;  // recreate before the next frame
  uint32_t recreations_ = 0;
  std::optional<ScreenshotRequest> shot_;  // for the next present()
  Buffer readback_;
  std::optional<Image> upload_;  // the CPU frame's GPU copy
};

// ContextOptions for a window: the instance extensions GLFW needs and
// VK_KHR_swapchain. Unsupported when GLFW finds no Vulkan loader.
Status add_window_extensions(ContextOptions& options);

}  // namespace wtex::runtime::window
