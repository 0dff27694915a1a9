// wavetex::GpuRenderer: the public face of the Vulkan runtime
// (sdk/include/wavetex/vulkan.h).
#include "runtime/viewer.h"
#include "runtime/vk_context.h"
#include "sdk/frame_blit.h"
#include "sdk/include/wavetex/vulkan.h"
#include "sdk/sdk_internal.h"

namespace wavetex {

struct GpuRenderer::Impl {
  // The viewer holds a reference to the context: declared first, destroyed last.
  std::unique_ptr<wtex::runtime::Context> context;
  std::unique_ptr<wtex::runtime::Viewer> viewer;
  std::string name;  // the file, for messages
  VulkanDevice handles;

  // Captured view `view` at width x height (0: captured); errors name the file.
  wtex::runtime::ViewSetup setup(uint32_t view, uint32_t width, uint32_t height) const;
  // Decodes and draws captured view `view`; errors name the file.
  wtex::runtime::FrameTimings render(uint32_t view, uint32_t width, uint32_t height);
  // The context, the container uploaded on it and the handles.
  static std::unique_ptr<Impl> open(std::unique_ptr<wtex::runtime::Context> context, const std::filesystem::path& path);
};

wtex::runtime::ViewSetup GpuRenderer::Impl::setup(uint32_t view, uint32_t width, uint32_t height) const {
  wtex::runtime::ViewRequest request;
  request.view_index = view;
  request.width = width;
  request.height = height;
  auto s = wtex::runtime::setup_view(viewer->container(), request);
  if (!s.ok()) throw Error(name + ": " + s.error().message());
  return std::move(s.value());
}

wtex::runtime::FrameTimings GpuRenderer::Impl::render(uint32_t view, uint32_t width, uint32_t height) {
  return detail::take(viewer->render(setup(view, width, height)));
}

std::unique_ptr<GpuRenderer::Impl> GpuRenderer::Impl::open(std::unique_ptr<wtex::runtime::Context> context,
                                                           const std::filesystem::path& path) {
  auto impl = std::make_unique<Impl>();
  impl->name = path.string();
  impl->context = std::move(context);
  impl->viewer = detail::take(wtex::runtime::Viewer::open(*impl->context, path, {}));
  const wtex::runtime::Context& c = *impl->context;
  impl->handles = {c.instance(), c.physical(), c.device(), c.queue(), c.queue_family()};
  return impl;
}

GpuRenderer::GpuRenderer(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
GpuRenderer::~GpuRenderer() = default;
GpuRenderer::GpuRenderer(GpuRenderer&&) noexcept = default;
GpuRenderer& GpuRenderer::operator=(GpuRenderer&&) noexcept = default;

GpuRenderer GpuRenderer::open(const std::filesystem::path& path, const GpuOptions& options) {
  wtex::runtime::ContextOptions co;
  co.device = options.device;
  co.validation = options.validation;
  auto ctx = wtex::runtime::Context::create(co);
  if (!ctx.ok()) throw Error("Vulkan: " + ctx.error().message());
  return GpuRenderer(Impl::open(std::move(ctx.value()), path));
}

GpuRenderer GpuRenderer::open_on(const std::filesystem::path& path, const VulkanDevice& device) {
  auto ctx = wtex::runtime::Context::adopt(
      {device.instance, device.physical, device.device, device.queue, device.queue_family});
  if (!ctx.ok()) throw Error("Vulkan: " + ctx.error().message());
  return GpuRenderer(Impl::open(std::move(ctx.value()), path));
}

const std::string& GpuRenderer::device_name() const { return impl_->context->device_name(); }

const VulkanDevice& GpuRenderer::vulkan() const { return impl_->handles; }

uint32_t GpuRenderer::validation_messages() const { return impl_->context->validation_faults(); }

GpuFrame GpuRenderer::render_view(uint32_t view, uint32_t width, uint32_t height) {
  const wtex::runtime::FrameTimings t = impl_->render(view, width, height);
  GpuFrame frame;
  frame.image = detail::from_image(detail::take(impl_->viewer->read_frame(true)));
  frame.decode_ms = t.decode_ms;
  frame.draw_ms = t.draw_ms;
  return frame;
}

GpuTimes GpuRenderer::render_view_into(uint32_t view, const TargetImage& target) {
  if (target.image == VK_NULL_HANDLE || target.width == 0 || target.height == 0)
    throw Error(impl_->name + ": render_view_into needs a target image and its size");
  const wtex::runtime::FrameTimings t = impl_->render(view, target.width, target.height);
  // The viewer made the frame at the target's size: a 1:1 blit (with the
  // format conversion the blit does).
  detail::blit_frame(*impl_->context, *impl_->viewer->frame_target(), target);
  return {t.decode_ms, t.draw_ms};
}

void GpuRenderer::record_view_into(VkCommandBuffer cb, uint32_t view, const TargetImage& target) {
  if (cb == VK_NULL_HANDLE || target.image == VK_NULL_HANDLE || target.width == 0 || target.height == 0)
    throw Error(impl_->name + ": record_view_into needs a command buffer, a target image and its size");
  // Before anything is recorded: a refused target leaves `cb` as it was.
  detail::check_blit_target(*impl_->context, target);
  detail::take(impl_->viewer->record(cb, impl_->setup(view, target.width, target.height)));
  detail::record_blit(cb, *impl_->viewer->frame_target(), target);
}

}  // namespace wavetex
