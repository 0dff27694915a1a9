// wavetex::GpuRenderer: the public face of the Vulkan runtime
// (sdk/include/wavetex/vulkan.h).
#include "runtime/viewer.h"
#include "runtime/vk_context.h"
#include "sdk/include/wavetex/vulkan.h"
#include "sdk/sdk_internal.h"

namespace wavetex {

struct GpuRenderer::Impl {
  // The viewer holds a reference to the context: declared first, destroyed last.
  std::unique_ptr<wtex::runtime::Context> context;
  std::unique_ptr<wtex::runtime::Viewer> viewer;
  std::string name;  // the file, for messages
};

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
  return GpuRenderer(std::move(impl));
}

const std::string& GpuRenderer::device_name() const { return impl_->context->device_name(); }

GpuFrame GpuRenderer::render_view(uint32_t view, uint32_t width, uint32_t height) {
  wtex::runtime::Viewer& v = *impl_->viewer;
  wtex::runtime::ViewRequest request;
  request.view_index = view;
  request.width = width;
  request.height = height;
  auto setup = wtex::runtime::setup_view(v.container(), request);
  if (!setup.ok()) throw Error(impl_->name + ": " + setup.error().message());
  const wtex::runtime::FrameTimings t = detail::take(v.render(setup.value()));
  GpuFrame frame;
  frame.image = detail::from_image(detail::take(v.read_frame(true)));
  frame.decode_ms = t.decode_ms;
  frame.draw_ms = t.draw_ms;
  return frame;
}

}  // namespace wavetex
