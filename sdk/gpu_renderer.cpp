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

  // Decodes and draws captured view `view`; errors name the file.
  wtex::runtime::FrameTimings render(uint32_t view, uint32_t width, uint32_t height);
};

wtex::runtime::FrameTimings GpuRenderer::Impl::render(uint32_t view, uint32_t width, uint32_t height) {
  wtex::runtime::ViewRequest request;
  request.view_index = view;
  request.width = width;
  request.height = height;
  auto setup = wtex::runtime::setup_view(viewer->container(), request);
  if (!setup.ok()) throw Error(name + ": " + setup.error().message());
  return detail::take(viewer->render(setup.value()));
}

GpuRenderer::GpuRenderer(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
GpuRenderer::~GpuRenderer() = default;
GpuRenderer::GpuRenderer(GpuRenderer&&) noexcept = default;
GpuRenderer& GpuRenderer::operator=(GpuRenderer&&) noexcept = default;

GpuRenderer GpuRenderer::open(const std::filesystem::path& path, const GpuOptions& options) {
  wtex::runtime::ContextOptions co;
  co.device = options.device;
  co.validation = options.validation;
  auto impl = std::make_unique<Impl>();
  impl->name = path.string();
  auto ctx = wtex::runtime::Context::create(co);
  if (!ctx.ok()) throw Error("Vulkan: " + ctx.error().message());
  impl->context = std::move(ctx.value());
  impl->viewer = detail::take(wtex::runtime::Viewer::open(*impl->context, path, {}));
  const wtex::runtime::Context& c = *impl->context;
  impl->handles = {c.instance(), c.physical(), c.device(), c.queue(), c.queue_family()};
  return GpuRenderer(std::move(impl));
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

}  // namespace wavetex
