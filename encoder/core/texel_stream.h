// The samples of a texel session (docs/session.md, "texel"): one square
// patch seen at every point of the sampling grid, read from the session's
// float32 tensor (axes…, polarizer, height, width, channels) one slice of
// its first axis at a time, so that a tensor of gigabytes is never held
// (docs/encoder.md, "Texel sessions"). Every texel at every grid point is a
// sample; one whose polarizer values are not all finite is masked (not
// measured: filled like an unseen sample) and counted.
#pragma once

#include <cstdint>
#include <filesystem>
#include <vector>

#include "common/core/result.h"
#include "encoder/core/capture_grid.h"
#include "encoder/core/sample_store.h"
#include "encoder/core/separation.h"
#include "encoder/core/texel_sampler.h"

namespace wtex::encoder {

class TexelStream final : public SampleStore {
 public:
  // Opens the tensor, checks its header against the session's shape, and
  // counts the valid and the masked samples in one pass. `setup` (views,
  // lights, grid) is what scatter() evaluates the model with.
  static Result<std::unique_ptr<TexelStream>> open(const std::filesystem::path& tensor, const CaptureGrid& grid,
                                                   const std::vector<double>& polarizer_deg, int patch_size, int threads);

  size_t face_count() const override { return 1; }
  bool face_observed(size_t) const override { return valid_ > 0; }
  uint64_t valid_samples() const override { return valid_; }
  uint64_t masked_samples() const { return masked_; }
  Status visit(size_t face, const SampleVisitor& visit) const override;
  Status scatter(const ResidualContext& ctx, size_t face, const ChannelBlocks& blocks,
                 std::vector<uint8_t>& present) const override;
  bool streams() const override { return true; }

 private:
  TexelStream(std::filesystem::path tensor, PolarizerSeparator separator, size_t grid, int m, int threads);

  // Calls use(grid_point, texel, separated diffuse, separated specular) for
  // every valid sample, slice by slice; within a slice the grid points run
  // in parallel chunks when `parallel` (use must then be thread-safe).
  template <typename Use>
  Status for_each_valid(bool parallel, Use&& use) const;

  std::filesystem::path tensor_;
  PolarizerSeparator separator_;
  size_t grid_ = 0;          // grid points
  int m_ = 0;                // patch side
  int threads_ = 0;
  uint64_t valid_ = 0, masked_ = 0;
};

// The sampler setup of a texel session: per grid point the view direction
// (as a camera centre on the unit sphere around the patch at the origin)
// and the one light (a position on the unit sphere, no falloff), from the
// axes' zenith and azimuth values (docs/scene.md, "Texel grids"); an axis
// the session lacks is 0°. InvalidData naming `what` for an axis name that
// is not one of light_azimuth, light_zenith, view_azimuth, view_zenith.
Status fill_texel_views(const Session& session, const CaptureGrid& grid, const std::string& what,
                        SamplerSetup& setup);

// The view direction (as a camera centre) and the light at one value per
// session axis, on the grid or between its values.
struct TexelPoint {
  glm::vec3 view_centre{0.0f, 0.0f, 1.0f};
  LightSample light;
};
Result<TexelPoint> texel_point(const Session& session, const std::vector<double>& axis_values, const std::string& what);

}  // namespace wtex::encoder
