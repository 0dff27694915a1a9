// Image-space CPU reference render of a container for one view (Vulkan-free):
// a ray per pixel centre, nearest hit over all faces, the same clamped
// bilinear patch lookup (common/decode/patch_lookup.h) and reflection model
// over the lights (common/decode/point_light_shading.h) as the fragment
// shader, and the CPU residual decode (BlockDecoder, blended over the view's
// weights).
#pragma once

#include "common/container/container_reader.h"
#include "common/core/result.h"
#include "common/image/image.h"
#include "runtime/view_setup.h"

namespace wtex::runtime {

enum class RenderMode { Full, Model, Residual, Diffuse, Specular };
Result<RenderMode> parse_render_mode(const std::string& name);

struct CpuRender {
  ImageF color;     // RGB, linear
  ImageF coverage;  // 1 channel: 1 where a face was hit
};

// `budget` is the --budget fraction of every block's entries.
Result<CpuRender> render_cpu_reference(const container::ContainerView& c, const ViewSetup& view, RenderMode mode,
                                       double budget);

// The residual atlas of a view on the CPU: channel-major layers of
// width*height floats (the layout the GPU decode writes). Texels of no face are 0.
Result<std::vector<float>> decode_residual_atlas_cpu(const container::ContainerView& c,
                                                     const std::vector<decode::GridWeight>& weights, double budget);
// The same atlas at a point of the sampling grid (one position per axis, in
// the axes' units) decoded with the point decoder (common/decode/point_decoder.h:
// per axis the 1-D synthesis rows blended at the position, their product
// per entry), independently of the interpolation weights the GPU gets.
// Separable blocks only (InvalidArgument otherwise).
Result<std::vector<float>> decode_residual_atlas_at_point_cpu(const container::ContainerView& c,
                                                              const std::vector<double>& positions, double budget);

}  // namespace wtex::runtime
