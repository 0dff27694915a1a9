#include "runtime/window/window_presenter.h"

#include <algorithm>
#include <array>
#include <cstring>
#include <utility>

#define GLFW_INCLUDE_VULKAN
#include <GLFW/glfw3.h>
#include <imgui.h>
#include <imgui_impl_vulkan.h>

#include "common/image/png_io.h"
#include "common/image/srgb.h"
#include "runtime/viewer.h"
#include "runtime/vk_object.h"

namespace wtex::runtime::window {

namespace {
constexpr VkImageUsageFlags kSwapUsage =
    VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT;
bool bgra(VkFormat f) { return f == VK_FORMAT_B8G8R8A8_SRGB; }
// ImGui's Vulkan backend cannot return a failed call: it hands the result
// to check_vk and carries on. Carrying on after a failed vkAllocateMemory
// binds and draws a buffer without memory, which crashed lavapipe (found by
// WindowFaults). So check_vk throws, and every call into the backend goes
// through imgui_backend(), which turns the throw into an error that ends
// the frame. The backend does not say which of its calls failed.
struct ImGuiBackendFailure {
  VkResult result;
};
void check_vk(VkResult r) {
  if (r < 0) throw ImGuiBackendFailure{r};  // negative results are errors; positive ones are not failures
}
template <typename F>
Status imgui_backend(const char* what, F&& call) {
  try {
    call();
  } catch (const ImGuiBackendFailure& e) {
    return vk_error(e.result, std::string("the ImGui Vulkan backend (") + what + ")");
  }
  return ok_status();
}
}  // namespace

Status add_window_extensions(ContextOptions& options) {
  if (!glfwVulkanSupported()) return make_error(ErrorCode::Unsupported, "GLFW found no Vulkan loader");
  uint32_t n = 0;
  const char** names = glfwGetRequiredInstanceExtensions(&n);
  if (!names || n == 0) return make_error(ErrorCode::Unsupported, "GLFW names no Vulkan surface extensions for this display");
  for (uint32_t i = 0; i < n; ++i) options.instance_extensions.emplace_back(names[i]);
  options.device_extensions.emplace_back(VK_KHR_SWAPCHAIN_EXTENSION_NAME);
  return ok_status();
}

Result<std::unique_ptr<WindowPresenter>> WindowPresenter::create(const Context& ctx, GLFWwindow* window,
                                                                 const PresenterOptions& options) {
  std::unique_ptr<WindowPresenter> p(new WindowPresenter(ctx, window));
  p->options_ = options;
  WTEX_TRY(p->create_surface());
  WTEX_TRY(p->choose_format());
  WTEX_TRY(p->create_render_pass());
  WTEX_TRY(p->create_sync());
  auto ok = p->begin_frame();
  if (!ok) return ok.error();
  WTEX_TRY(p->init_imgui());
  return p;
}

WindowPresenter::~WindowPresenter() {
  vkDeviceWaitIdle(ctx_.device());
  // Shutdown only destroys; a destructor must not throw all the same.
  if (imgui_ready_) (void)imgui_backend("shutting down", [] { ImGui_ImplVulkan_Shutdown(); });
  // What uses the swapchain, the swapchain, then the surface under it.
  imgui_pool_.reset();
  destroy_swapchain_views();
  swapchain_.reset();
  surface_.reset();
}

Status WindowPresenter::create_surface() {
  VkSurfaceKHR surface = VK_NULL_HANDLE;
  WTEX_VK(glfwCreateWindowSurface(ctx_.instance(), window_, nullptr, &surface), "glfwCreateWindowSurface");
  VkInstance instance = ctx_.instance();
  // Not named: an instance-level object, whose handle the loader may pass to
  // the driver's name call unwrapped (lavapipe crashes on the instance's).
  surface_ = VkOwner<VkSurfaceKHR>(surface, [instance](VkSurfaceKHR h) { vkDestroySurfaceKHR(instance, h, nullptr); });
  VkBool32 supported = VK_FALSE;
  WTEX_VK(vkGetPhysicalDeviceSurfaceSupportKHR(ctx_.physical(), ctx_.queue_family(), surface, &supported),
          "vkGetPhysicalDeviceSurfaceSupportKHR");
  if (!supported)
    return make_error(ErrorCode::Unsupported, "device '" + ctx_.device_name() + "' cannot present to this window");
  return ok_status();
}

Status WindowPresenter::create_sync() {
  VkDevice dev = ctx_.device();
  VkSemaphoreCreateInfo si{VK_STRUCTURE_TYPE_SEMAPHORE_CREATE_INFO};
  VkSemaphore acquired;
  WTEX_VK(vkCreateSemaphore(dev, &si, nullptr, &acquired), "vkCreateSemaphore");
  acquired_ = own(ctx_, acquired, "swapchain image acquired");
  VkFenceCreateInfo fi{VK_STRUCTURE_TYPE_FENCE_CREATE_INFO};
  fi.flags = VK_FENCE_CREATE_SIGNALED_BIT;
  VkFence fence;
  WTEX_VK(vkCreateFence(dev, &fi, nullptr, &fence), "vkCreateFence");
  in_flight_ = own(ctx_, fence, "window frame in flight");
  VkCommandBufferAllocateInfo ai{VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO};
  ai.commandPool = ctx_.command_pool();
  ai.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
  ai.commandBufferCount = 1;
  VkCommandBuffer cb;
  WTEX_VK(vkAllocateCommandBuffers(dev, &ai, &cb), "vkAllocateCommandBuffers");
  VkCommandPool pool = ctx_.command_pool();
  cb_ = VkOwner<VkCommandBuffer>(cb, [dev, pool](VkCommandBuffer h) { vkFreeCommandBuffers(dev, pool, 1, &h); });
  name_object(ctx_, VK_OBJECT_TYPE_COMMAND_BUFFER, cb, "window frame");
  return ok_status();
}

Status WindowPresenter::wait_idle() const {
  const VkFence fence = in_flight_;
  WTEX_VK(vkWaitForFences(ctx_.device(), 1, &fence, VK_TRUE, UINT64_MAX), "vkWaitForFences");
  return ok_status();
}

Status WindowPresenter::choose_format() {
  uint32_t n = 0;
  const VkSurfaceKHR surface = surface_;
  vkGetPhysicalDeviceSurfaceFormatsKHR(ctx_.physical(), surface, &n, nullptr);
  std::vector<VkSurfaceFormatKHR> formats(n);
  if (n) vkGetPhysicalDeviceSurfaceFormatsKHR(ctx_.physical(), surface, &n, formats.data());
  bool found = false;
  for (VkFormat want : {VK_FORMAT_B8G8R8A8_SRGB, VK_FORMAT_R8G8B8A8_SRGB})
    for (const auto& f : formats)
      if (!found && f.format == want && f.colorSpace == VK_COLOR_SPACE_SRGB_NONLINEAR_KHR) {
        format_ = f;
        found = true;
      }
  // Only sRGB targets: the blit then encodes linear to sRGB exactly like
  // the headless PNG writer, so the window shows what --headless writes.
  if (!found) return make_error(ErrorCode::Unsupported, "the window surface offers no 8-bit sRGB format");
  VkFormatProperties dst, src32, src16;
  vkGetPhysicalDeviceFormatProperties(ctx_.physical(), format_.format, &dst);
  // The sources: the viewer's frame target (either --frame-format) and the
  // RGBA32F upload of CPU-side frames.
  vkGetPhysicalDeviceFormatProperties(ctx_.physical(), VK_FORMAT_R32G32B32A32_SFLOAT, &src32);
  vkGetPhysicalDeviceFormatProperties(ctx_.physical(), VK_FORMAT_R16G16B16A16_SFLOAT, &src16);
  if (!(dst.optimalTilingFeatures & VK_FORMAT_FEATURE_BLIT_DST_BIT) ||
      !(src32.optimalTilingFeatures & VK_FORMAT_FEATURE_BLIT_SRC_BIT) ||
      !(src16.optimalTilingFeatures & VK_FORMAT_FEATURE_BLIT_SRC_BIT))
    return make_error(ErrorCode::Unsupported, "device '" + ctx_.device_name() + "' cannot blit float frames to the swapchain");
  uint32_t pn = 0;
  vkGetPhysicalDeviceSurfacePresentModesKHR(ctx_.physical(), surface, &pn, nullptr);
  std::vector<VkPresentModeKHR> modes(pn);
  if (pn) vkGetPhysicalDeviceSurfacePresentModesKHR(ctx_.physical(), surface, &pn, modes.data());
  present_mode_ = VK_PRESENT_MODE_FIFO_KHR;  // always supported; vsync
  if (!options_.vsync) {
    auto has = [&](VkPresentModeKHR m) { return std::find(modes.begin(), modes.end(), m) != modes.end(); };
    if (has(VK_PRESENT_MODE_MAILBOX_KHR)) present_mode_ = VK_PRESENT_MODE_MAILBOX_KHR;
    else if (has(VK_PRESENT_MODE_IMMEDIATE_KHR)) present_mode_ = VK_PRESENT_MODE_IMMEDIATE_KHR;
  }
  return ok_status();
}

const char* WindowPresenter::present_mode_name() const {
  switch (present_mode_) {
    case VK_PRESENT_MODE_MAILBOX_KHR: return "mailbox (no vsync)";
    case VK_PRESENT_MODE_IMMEDIATE_KHR: return "immediate (no vsync)";
    default: return options_.vsync ? "fifo (vsync)" : "fifo (vsync; the surface offers no other mode)";
  }
}

Status WindowPresenter::create_render_pass() {
  // The overlay pass: loads the blitted frame, draws ImGui on top.
  VkAttachmentDescription att{};
  att.format = format_.format;
  att.samples = VK_SAMPLE_COUNT_1_BIT;
  att.loadOp = VK_ATTACHMENT_LOAD_OP_LOAD;
  att.storeOp = VK_ATTACHMENT_STORE_OP_STORE;
  att.stencilLoadOp = VK_ATTACHMENT_LOAD_OP_DONT_CARE;
  att.stencilStoreOp = VK_ATTACHMENT_STORE_OP_DONT_CARE;
  att.initialLayout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
  att.finalLayout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
  VkAttachmentReference ref{0, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL};
  VkSubpassDescription sub{};
  sub.pipelineBindPoint = VK_PIPELINE_BIND_POINT_GRAPHICS;
  sub.colorAttachmentCount = 1;
  sub.pColorAttachments = &ref;
  VkRenderPassCreateInfo rp{VK_STRUCTURE_TYPE_RENDER_PASS_CREATE_INFO};
  rp.attachmentCount = 1;
  rp.pAttachments = &att;
  rp.subpassCount = 1;
  rp.pSubpasses = &sub;
  VkRenderPass pass;
  WTEX_VK(vkCreateRenderPass(ctx_.device(), &rp, nullptr, &pass), "vkCreateRenderPass (overlay)");
  pass_ = own(ctx_, pass, "overlay render pass");
  return ok_status();
}

void WindowPresenter::destroy_swapchain_views() {
  framebuffers_.clear();
  views_.clear();
  rendered_.clear();
  images_.clear();
}

Status WindowPresenter::create_swapchain() {
  VkDevice dev = ctx_.device();
  VkSurfaceCapabilitiesKHR caps;
  WTEX_VK(vkGetPhysicalDeviceSurfaceCapabilitiesKHR(ctx_.physical(), surface_, &caps),
          "vkGetPhysicalDeviceSurfaceCapabilitiesKHR");
  if ((caps.supportedUsageFlags & kSwapUsage) != kSwapUsage)
    return make_error(ErrorCode::Unsupported, "swapchain images cannot be blitted to and copied from on this surface");
  int fw = 0, fh = 0;
  glfwGetFramebufferSize(window_, &fw, &fh);
  uint32_t w = uint32_t(std::max(fw, 0)), h = uint32_t(std::max(fh, 0));
  if (caps.currentExtent.width != 0xFFFFFFFFu) {
    w = caps.currentExtent.width;
    h = caps.currentExtent.height;
  }
  w = std::clamp(w, caps.minImageExtent.width, caps.maxImageExtent.width);
  h = std::clamp(h, caps.minImageExtent.height, caps.maxImageExtent.height);
  uint32_t count = caps.minImageCount + 1;
  if (caps.maxImageCount > 0) count = std::min(count, caps.maxImageCount);
  VkSwapchainCreateInfoKHR ci{VK_STRUCTURE_TYPE_SWAPCHAIN_CREATE_INFO_KHR};
  ci.surface = surface_;
  ci.minImageCount = count;
  ci.imageFormat = format_.format;
  ci.imageColorSpace = format_.colorSpace;
  ci.imageExtent = {w, h};
  ci.imageArrayLayers = 1;
  ci.imageUsage = kSwapUsage;
  ci.imageSharingMode = VK_SHARING_MODE_EXCLUSIVE;
  ci.preTransform = caps.currentTransform;
  ci.compositeAlpha = (caps.supportedCompositeAlpha & VK_COMPOSITE_ALPHA_OPAQUE_BIT_KHR)
                          ? VK_COMPOSITE_ALPHA_OPAQUE_BIT_KHR
                          : VkCompositeAlphaFlagBitsKHR(caps.supportedCompositeAlpha & -caps.supportedCompositeAlpha);
  ci.presentMode = present_mode_;
  ci.clipped = VK_TRUE;
  ci.oldSwapchain = swapchain_;
  VkSwapchainKHR sc = VK_NULL_HANDLE;
  const VkResult r = vkCreateSwapchainKHR(dev, &ci, nullptr, &sc);
  // The old swapchain goes whether or not the new one came.
  destroy_swapchain_views();
  swapchain_.reset();
  WTEX_VK(r, "vkCreateSwapchainKHR");
  swapchain_ = own(ctx_, sc, "swapchain");
  extent_w_ = w;
  extent_h_ = h;
  min_images_ = std::max<uint32_t>(caps.minImageCount, 2);
  WTEX_TRY(create_swapchain_views(w, h));
  auto rb = create_buffer(ctx_, uint64_t(w) * h * 4, VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                          VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT,
                          "screenshot read-back");
  if (!rb) return rb.error();
  readback_ = std::move(rb.value());
  if (imgui_ready_) WTEX_TRY(imgui_backend("resizing", [&] { ImGui_ImplVulkan_SetMinImageCount(min_images_); }));
  ++recreations_;
  stale_ = false;
  return ok_status();
}

Status WindowPresenter::create_swapchain_views(uint32_t w, uint32_t h) {
  VkDevice dev = ctx_.device();
  uint32_t n = 0;
  vkGetSwapchainImagesKHR(dev, swapchain_, &n, nullptr);
  images_.resize(n);
  WTEX_VK(vkGetSwapchainImagesKHR(dev, swapchain_, &n, images_.data()), "vkGetSwapchainImagesKHR");
  for (uint32_t i = 0; i < n; ++i) {
    const std::string name = "swapchain image " + std::to_string(i);
    name_object(ctx_, VK_OBJECT_TYPE_IMAGE, images_[i], name);
    VkImageViewCreateInfo vi{VK_STRUCTURE_TYPE_IMAGE_VIEW_CREATE_INFO};
    vi.image = images_[i];
    vi.viewType = VK_IMAGE_VIEW_TYPE_2D;
    vi.format = format_.format;
    vi.subresourceRange = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, 0, 1};
    VkImageView v;
    WTEX_VK(vkCreateImageView(dev, &vi, nullptr, &v), "vkCreateImageView (swapchain)");
    views_.push_back(own(ctx_, v, name + " view"));
    VkFramebufferCreateInfo fb{VK_STRUCTURE_TYPE_FRAMEBUFFER_CREATE_INFO};
    fb.renderPass = pass_;
    fb.attachmentCount = 1;
    fb.pAttachments = &v;
    fb.width = w;
    fb.height = h;
    fb.layers = 1;
    VkFramebuffer f;
    WTEX_VK(vkCreateFramebuffer(dev, &fb, nullptr, &f), "vkCreateFramebuffer (swapchain)");
    framebuffers_.push_back(own(ctx_, f, name + " overlay framebuffer"));
    VkSemaphoreCreateInfo si{VK_STRUCTURE_TYPE_SEMAPHORE_CREATE_INFO};
    VkSemaphore s;
    WTEX_VK(vkCreateSemaphore(dev, &si, nullptr, &s), "vkCreateSemaphore");
    rendered_.push_back(own(ctx_, s, name + " rendered"));
  }
  return ok_status();
}

Result<bool> WindowPresenter::begin_frame() {
  int fw = 0, fh = 0;
  glfwGetFramebufferSize(window_, &fw, &fh);
  if (fw <= 0 || fh <= 0) return false;  // minimized: no swapchain of zero size exists
  if (swapchain_.get() != VK_NULL_HANDLE && !stale_ && uint32_t(fw) == extent_w_ && uint32_t(fh) == extent_h_)
    return true;
  WTEX_TRY(wait_idle());
  WTEX_VK(vkDeviceWaitIdle(ctx_.device()), "vkDeviceWaitIdle");
  WTEX_TRY(create_swapchain());
  return extent_w_ > 0 && extent_h_ > 0;
}

Status WindowPresenter::init_imgui() {
  const VkDescriptorPoolSize size{VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 16};
  VkDescriptorPoolCreateInfo pi{VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO};
  pi.flags = VK_DESCRIPTOR_POOL_CREATE_FREE_DESCRIPTOR_SET_BIT;
  pi.maxSets = 16;
  pi.poolSizeCount = 1;
  pi.pPoolSizes = &size;
  VkDescriptorPool pool;
  WTEX_VK(vkCreateDescriptorPool(ctx_.device(), &pi, nullptr, &pool), "vkCreateDescriptorPool (imgui)");
  imgui_pool_ = own(ctx_, pool, "overlay descriptor pool");
  ImGui_ImplVulkan_InitInfo info{};
  info.Instance = ctx_.instance();
  info.PhysicalDevice = ctx_.physical();
  info.Device = ctx_.device();
  info.QueueFamily = ctx_.queue_family();
  info.Queue = ctx_.queue();
  info.DescriptorPool = imgui_pool_;
  info.MinImageCount = min_images_;
  info.ImageCount = uint32_t(images_.size());
  info.MSAASamples = VK_SAMPLE_COUNT_1_BIT;
  info.CheckVkResultFn = check_vk;
  bool started = false;
  WTEX_TRY(imgui_backend("starting", [&] { started = ImGui_ImplVulkan_Init(&info, pass_.get()); }));
  if (!started) return make_error(ErrorCode::Unsupported, "the ImGui Vulkan backend did not start");
  imgui_ready_ = true;
  Status font = ok_status();
  WTEX_TRY(ctx_.submit_and_wait([&](VkCommandBuffer cb) {
    font = imgui_backend("uploading its font", [&] { ImGui_ImplVulkan_CreateFontsTexture(cb); });
  }));
  WTEX_TRY(font);
  ImGui_ImplVulkan_DestroyFontUploadObjects();
  return ok_status();
}

Result<bool> WindowPresenter::present(const Frame& frame) {
  source_w_ = source_h_ = 0;  // the whole source image
  if (frame.image) return present_cpu(*frame.image);
  const Image* target = frame.viewer ? frame.viewer->frame_target() : nullptr;
  if (!target) return make_error(ErrorCode::InvalidArgument, "no frame was rendered to show");
  // A frame the governor rendered below full resolution fills the target's
  // top-left corner: the blit stretches that corner.
  source_w_ = frame.viewer->rendered_width();
  source_h_ = frame.viewer->rendered_height();
  return present_image(*target);
}

Result<bool> WindowPresenter::present_cpu(const ImageF& frame) {
  if (frame.channels < 3 || frame.width <= 0 || frame.height <= 0)
    return make_error(ErrorCode::InvalidArgument, "the window shows RGB frames");
  if (!upload_ || upload_->width != uint32_t(frame.width) || upload_->height != uint32_t(frame.height)) {
    upload_.reset();
    const ImageSpec spec{uint32_t(frame.width), uint32_t(frame.height), 1, VK_FORMAT_R32G32B32A32_SFLOAT,
                         VK_IMAGE_USAGE_TRANSFER_DST_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT | VK_IMAGE_USAGE_SAMPLED_BIT};
    auto img = create_image(ctx_, spec, "window CPU frame");
    if (!img) return img.error();
    upload_.emplace(std::move(img.value()));
  }
  std::vector<float> rgba(frame.pixel_count() * 4, 1.0f);
  for (size_t i = 0; i < frame.pixel_count(); ++i)
    for (int c = 0; c < 3; ++c) rgba[4 * i + c] = frame.data[i * frame.channels + c];
  WTEX_TRY(upload_image(ctx_, *upload_, as_bytes(rgba)));
  // upload_image leaves SHADER_READ_ONLY_OPTIMAL; the blit reads GENERAL like the Viewer's target.
  WTEX_TRY(ctx_.submit_and_wait([&](VkCommandBuffer cb) {
    image_barrier(cb, upload_->image, 1, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, VK_IMAGE_LAYOUT_GENERAL,
                  VK_ACCESS_TRANSFER_WRITE_BIT, VK_ACCESS_TRANSFER_READ_BIT, VK_PIPELINE_STAGE_TRANSFER_BIT,
                  VK_PIPELINE_STAGE_TRANSFER_BIT);
  }));
  return present_image(*upload_);
}

Result<bool> WindowPresenter::present_image(const Image& source) {
  // The screenshot belongs to this frame, whether or not it is shown.
  const std::optional<ScreenshotRequest> shot = std::exchange(shot_, std::nullopt);
  VkDevice dev = ctx_.device();
  WTEX_TRY(wait_idle());
  uint32_t index = 0;
  VkResult r = vkAcquireNextImageKHR(dev, swapchain_, UINT64_MAX, acquired_, VK_NULL_HANDLE, &index);
  if (r == VK_ERROR_OUT_OF_DATE_KHR) {
    stale_ = true;  // nothing was signalled; recreate and drop this frame
    return false;
  }
  if (r == VK_SUBOPTIMAL_KHR) stale_ = true;  // the image is usable; recreate after this frame
  else WTEX_VK(r, "vkAcquireNextImageKHR");
  const VkFence fence = in_flight_;
  WTEX_VK(vkResetFences(dev, 1, &fence), "vkResetFences");
  WTEX_TRY(record_and_submit(index, source, shot));
  const VkSemaphore rendered = rendered_[index];
  const VkSwapchainKHR swapchain = swapchain_;
  VkPresentInfoKHR pi{VK_STRUCTURE_TYPE_PRESENT_INFO_KHR};
  pi.waitSemaphoreCount = 1;
  pi.pWaitSemaphores = &rendered;
  pi.swapchainCount = 1;
  pi.pSwapchains = &swapchain;
  pi.pImageIndices = &index;
  r = vkQueuePresentKHR(ctx_.queue(), &pi);
  if (r == VK_ERROR_OUT_OF_DATE_KHR || r == VK_SUBOPTIMAL_KHR) stale_ = true;
  else WTEX_VK(r, "vkQueuePresentKHR");
  if (shot) {
    WTEX_TRY(wait_idle());
    WTEX_TRY(write_screenshot(*shot));
  }
  return true;
}

void WindowPresenter::record_blit(VkCommandBuffer cb, VkImage dst, const Image& src) const {
  // The source was finished by an earlier, waited-for submission; this
  // makes its colour / transfer writes visible to the blit, in the layout a
  // blit source wants (it goes back to GENERAL, where the Viewer keeps it).
  image_barrier(cb, src.image, 1, VK_IMAGE_LAYOUT_GENERAL, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
                VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT | VK_ACCESS_TRANSFER_WRITE_BIT, VK_ACCESS_TRANSFER_READ_BIT,
                VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT | VK_PIPELINE_STAGE_TRANSFER_BIT,
                VK_PIPELINE_STAGE_TRANSFER_BIT);
  image_barrier(cb, dst, 1, VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 0,
                VK_ACCESS_TRANSFER_WRITE_BIT, VK_PIPELINE_STAGE_TRANSFER_BIT, VK_PIPELINE_STAGE_TRANSFER_BIT);
  // Aspect kept: the largest centred rectangle of the full source's shape.
  const uint32_t sw = source_w_ ? source_w_ : src.width, sh = source_h_ ? source_h_ : src.height;
  const double s = std::min(double(extent_w_) / src.width, double(extent_h_) / src.height);  // sizes >= 1
  const int32_t w = std::max(1, int32_t(src.width * s + 0.5)), h = std::max(1, int32_t(src.height * s + 0.5));
  const int32_t x0 = (int32_t(extent_w_) - w) / 2, y0 = (int32_t(extent_h_) - h) / 2;
  if (w != int32_t(extent_w_) || h != int32_t(extent_h_)) {
    VkClearColorValue grey{{0.01f, 0.01f, 0.012f, 1.0f}};
    VkImageSubresourceRange range{VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, 0, 1};
    vkCmdClearColorImage(cb, dst, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, &grey, 1, &range);
    image_barrier(cb, dst, 1, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                  VK_ACCESS_TRANSFER_WRITE_BIT, VK_ACCESS_TRANSFER_WRITE_BIT, VK_PIPELINE_STAGE_TRANSFER_BIT,
                  VK_PIPELINE_STAGE_TRANSFER_BIT);
  }
  VkImageBlit blit{};
  blit.srcSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
  blit.srcOffsets[1] = {int32_t(sw), int32_t(sh), 1};
  // A governor-scaled frame is stretched smoothly; anything else as before.
  const bool scaled = sw != src.width || sh != src.height;
  blit.dstSubresource = blit.srcSubresource;
  blit.dstOffsets[0] = {x0, y0, 0};
  blit.dstOffsets[1] = {x0 + w, y0 + h, 1};
  vkCmdBlitImage(cb, src.image, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, dst, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 1,
                 &blit, scaled ? VK_FILTER_LINEAR : VK_FILTER_NEAREST);
  image_barrier(cb, src.image, 1, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, VK_IMAGE_LAYOUT_GENERAL,
                VK_ACCESS_TRANSFER_READ_BIT, 0, VK_PIPELINE_STAGE_TRANSFER_BIT, VK_PIPELINE_STAGE_BOTTOM_OF_PIPE_BIT);
}

void WindowPresenter::record_screenshot_copy(VkCommandBuffer cb, VkImage dst, ImageState& state) const {
  image_barrier(cb, dst, 1, state.layout, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, state.access,
                VK_ACCESS_TRANSFER_READ_BIT, state.stage, VK_PIPELINE_STAGE_TRANSFER_BIT);
  VkBufferImageCopy c{};
  c.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
  c.imageExtent = {extent_w_, extent_h_, 1};
  vkCmdCopyImageToBuffer(cb, dst, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, readback_.buffer, 1, &c);
  VkBufferMemoryBarrier hb{VK_STRUCTURE_TYPE_BUFFER_MEMORY_BARRIER};
  hb.srcAccessMask = VK_ACCESS_TRANSFER_WRITE_BIT;
  hb.dstAccessMask = VK_ACCESS_HOST_READ_BIT;
  hb.srcQueueFamilyIndex = hb.dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
  hb.buffer = readback_.buffer;
  hb.size = VK_WHOLE_SIZE;
  vkCmdPipelineBarrier(cb, VK_PIPELINE_STAGE_TRANSFER_BIT, VK_PIPELINE_STAGE_HOST_BIT, 0, 0, nullptr, 1, &hb, 0,
                       nullptr);
  state = {VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, VK_ACCESS_TRANSFER_READ_BIT, VK_PIPELINE_STAGE_TRANSFER_BIT};
}

Status WindowPresenter::record_overlay(VkCommandBuffer cb, uint32_t index, ImageState& state) const {
  VkImage dst = images_[index];
  image_barrier(cb, dst, 1, state.layout, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL, state.access,
                VK_ACCESS_COLOR_ATTACHMENT_READ_BIT | VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT,
                VK_PIPELINE_STAGE_TRANSFER_BIT, VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT);
  VkRenderPassBeginInfo rb{VK_STRUCTURE_TYPE_RENDER_PASS_BEGIN_INFO};
  rb.renderPass = pass_;
  rb.framebuffer = framebuffers_[index];
  rb.renderArea = {{0, 0}, {extent_w_, extent_h_}};
  vkCmdBeginRenderPass(cb, &rb, VK_SUBPASS_CONTENTS_INLINE);
  if (ImDrawData* dd = ImGui::GetDrawData(); dd && dd->Valid)
    WTEX_TRY(imgui_backend("drawing the overlay", [&] { ImGui_ImplVulkan_RenderDrawData(dd, cb); }));
  vkCmdEndRenderPass(cb);
  state = {VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL, VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT,
           VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT};
  return ok_status();
}

Status WindowPresenter::record_and_submit(uint32_t index, const Image& src, const std::optional<ScreenshotRequest>& shot) {
  VkCommandBuffer cb = cb_;
  WTEX_VK(vkResetCommandBuffer(cb, 0), "vkResetCommandBuffer");
  VkCommandBufferBeginInfo bi{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
  bi.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
  WTEX_VK(vkBeginCommandBuffer(cb, &bi), "vkBeginCommandBuffer");
  VkImage dst = images_[index];
  record_blit(cb, dst, src);
  // A screenshot copies the swapchain image before the overlay or after it.
  ImageState state{VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, VK_ACCESS_TRANSFER_WRITE_BIT, VK_PIPELINE_STAGE_TRANSFER_BIT};
  if (shot && !shot->overlay) record_screenshot_copy(cb, dst, state);
  WTEX_TRY(record_overlay(cb, index, state));
  if (shot && shot->overlay) record_screenshot_copy(cb, dst, state);
  image_barrier(cb, dst, 1, state.layout, VK_IMAGE_LAYOUT_PRESENT_SRC_KHR, state.access, 0, state.stage,
                VK_PIPELINE_STAGE_BOTTOM_OF_PIPE_BIT);
  WTEX_VK(vkEndCommandBuffer(cb), "vkEndCommandBuffer");
  const VkPipelineStageFlags wait_stage = VK_PIPELINE_STAGE_TRANSFER_BIT;
  const VkSemaphore acquired = acquired_, rendered = rendered_[index];
  VkSubmitInfo si{VK_STRUCTURE_TYPE_SUBMIT_INFO};
  si.waitSemaphoreCount = 1;
  si.pWaitSemaphores = &acquired;
  si.pWaitDstStageMask = &wait_stage;
  si.commandBufferCount = 1;
  si.pCommandBuffers = &cb;
  si.signalSemaphoreCount = 1;
  si.pSignalSemaphores = &rendered;
  WTEX_VK(vkQueueSubmit(ctx_.queue(), 1, &si, in_flight_), "vkQueueSubmit (window frame)");
  return ok_status();
}

Status WindowPresenter::write_screenshot(const ScreenshotRequest& shot) {
  void* p = nullptr;
  WTEX_VK(vkMapMemory(ctx_.device(), readback_.memory, 0, VK_WHOLE_SIZE, 0, &p), "vkMapMemory");
  const uint8_t* px = static_cast<const uint8_t*>(p);
  // The swapchain holds sRGB codes: decoded here and encoded again by the
  // writer, which gives the same bytes back (srgb_png_test) and marks the
  // file sRGB like a headless PNG (a linear gAMA 1.0 chunk on sRGB codes
  // made viewers show it washed out).
  std::array<float, 256> linear{};
  for (size_t code = 0; code < linear.size(); ++code) linear[code] = srgb_to_linear(float(code) / 255.0f);
  ImageF img(int(extent_w_), int(extent_h_), 3);
  const bool swap = bgra(format_.format);
  for (size_t i = 0; i < img.pixel_count(); ++i)
    for (int c = 0; c < 3; ++c) img.data[3 * i + c] = linear[px[4 * i + (swap ? 2 - c : c)]];
  vkUnmapMemory(ctx_.device(), readback_.memory);
  return write_png(img, shot.path, 8, TransferFunction::Srgb);
}

}  // namespace wtex::runtime::window
