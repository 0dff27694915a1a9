// Viewer::record: a frame recorded into an application's command buffer
// (wavetex::GpuRenderer::record_view_into) rather than submitted by the
// viewer; the same decode plan and draw as Viewer::render.
#include "runtime/viewer.h"

namespace wtex::runtime {

Status Viewer::record_decode(VkCommandBuffer cb, const SlotDecode& d, FrameTimings& t) {
  auto blocks = decoder_->prepare(d.slot, d.weights, d.blocks);
  if (!blocks) {
    slots_.failed(d.slot);
    return blocks.error();
  }
  t.table_ms += decoder_->last_table_ms();
  decoder_->record(cb);
  // The slot holds the decode once the application's submission has run,
  // which record()'s contract puts before the next frame.
  slots_.decoded(d);
  t.decoded = true;
  ++t.decodes;
  t.decoded_blocks += blocks.value();
  return ok_status();
}

Result<FrameTimings> Viewer::record(VkCommandBuffer cb, const ViewSetup& view) {
  if (cb == VK_NULL_HANDLE) return make_error(ErrorCode::InvalidArgument, "record needs a command buffer");
  WTEX_TRY(ensure_renderer(view.width, view.height));
  FrameTimings t;
  std::array<float, kResidualSlots> weights{};
  if (const auto plan = residual_plan(view, t)) {
    // All but the last decode now, on the queue: the decoder's prepared
    // state (its synthesis row) holds one decode at a time.
    for (size_t i = 0; i + 1 < plan->decodes.size(); ++i) WTEX_TRY(run_decode(plan->decodes[i], t));
    if (!plan->decodes.empty()) WTEX_TRY(record_decode(cb, plan->decodes.back(), t));
    weights = plan->draw_weights;
  }
  WTEX_TRY(set_frame_uniforms(view, weights, 1.0));
  renderer_->record(cb);
  t.frame_ms = t.decode_ms;
  return t;
}

}  // namespace wtex::runtime
