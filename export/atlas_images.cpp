// The atlases wtex-export writes: the decoded albedo, a captured view's
// residual, and the two summed into a base colour.
#include <algorithm>

#include "common/decode/decoded_parameters.h"
#include "export/export_model.h"
#include "runtime/cpu_reference_renderer.h"
#include "runtime/view_setup.h"

namespace wtex::exporter {

Result<ImageF> albedo_image(const container::ContainerView& c, const std::string& what) {
  if (!c.diffuse)
    return make_error(ErrorCode::NotFound, what + ": no diffuse section to export (method " + c.metadata.method + ")");
  auto a = decode::decode_albedo(*c.diffuse);
  if (!a) return make_error(a.error().code(), what + ": " + a.error().detail());
  WTEX_TRY(check_image_shape(static_cast<int>(a->width), static_cast<int>(a->height), 3, what + ": albedo atlas"));
  ImageF img(static_cast<int>(a->width), static_cast<int>(a->height), 3);
  img.data = std::move(a->rgb);
  return img;
}

Result<ImageF> residual_image(const container::ContainerView& c, uint32_t view, double budget, const std::string& what) {
  runtime::ViewRequest request;
  request.view_index = view;
  auto setup = runtime::setup_view(c, request);
  if (!setup) return make_error(setup.error().code(), what + ": --view " + std::to_string(view) + ": " + setup.error().detail());
  auto layers = runtime::decode_residual_atlas_cpu(c, setup->weights, budget);
  if (!layers) return make_error(layers.error().code(), what + ": " + layers.error().detail());
  const int W = static_cast<int>(c.atlas.width), H = static_cast<int>(c.atlas.height);
  WTEX_TRY(check_image_shape(W, H, 3, what + ": residual atlas"));
  ImageF img(W, H, 3);
  const size_t plane = img.pixel_count();
  for (size_t ch = 0; ch < 3; ++ch)
    for (size_t i = 0; i < plane; ++i) img.data[i * 3 + ch] = layers.value()[ch * plane + i];
  return img;
}

// Adding the residual to K_d is exact where the texel faces a light of unit
// intensity head-on (eq. 1: input = K_d (N.L) I + specular + residual) and an
// approximation elsewhere: docs/export.md, "--view".
ImageF baked_base_color(const ImageF& albedo, const ImageF& residual) {
  ImageF out = albedo;
  for (size_t i = 0; i < out.data.size(); ++i) out.data[i] = std::clamp(albedo.data[i] + residual.data[i], 0.0f, 1.0f);
  return out;
}

}  // namespace wtex::exporter
