// Loading an image session and sampling it at the atlas texels: the part of
// the pipeline that wtex-encode and wtex-eval share, so that both score the
// same set of valid texel samples.
#pragma once

#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "common/image/image.h"
#include "common/mesh/mesh.h"
#include "common/session/session.h"
#include "encoder/core/capture_grid.h"
#include "encoder/core/cluster.h"
#include "encoder/core/depth_map.h"
#include "encoder/core/disk_sample_store.h"
#include "encoder/core/holdout.h"
#include "encoder/core/sampling_options.h"
#include "encoder/core/sample_cache.h"
#include "encoder/core/texel_geometry.h"
#include "encoder/core/texel_sampler.h"

namespace wtex::raycast {
class Raycaster;
}

namespace wtex::encoder {

struct SamplingStats {
  double load_seconds = 0, depth_seconds = 0, sample_seconds = 0;
  uint64_t depth_rays = 0, shadow_rays = 0;
  uint64_t saturated_samples = 0, depth_edge_samples = 0;
  uint64_t masked_samples = 0;  // texel sessions: samples with a non-finite value
};

// Everything the later stages need. Not movable: the sampler setup points
// into it.
struct SampledSession {
  Session session;
  Mesh mesh;
  std::vector<ImageF> images;
  CaptureGrid grid;
  TexelGeometry geometry;
  TexelDensity density = TexelDensity::Fixed;  // how geometry.atlas chose its sides
  std::unique_ptr<raycast::Raycaster> raycaster;
  std::vector<DepthMap> depth;
  std::unique_ptr<ShadowMasks> shadow_masks;  // with the shadow test: per-pixel shadow state
  SamplerSetup setup;
  SampleCache cache;                          // image sessions: every valid sample in memory…
  std::unique_ptr<DiskSampleStore> sample_file;  // …or in a temporary file
  std::unique_ptr<SampleStore> texel_stream;  // texel sessions: the tensor file, streamed
  // With more than one process (cluster.h): this process's faces, and its
  // samples seen with every process's face flags and sample count.
  const Cluster* cluster = nullptr;  // null: one process
  FaceShare share;                   // every face with one process
  std::unique_ptr<SampleStore> shard;
  // The faces whose samples this process holds.
  FaceShare own_faces() const { return cluster ? share : FaceShare{0, samples().face_count()}; }
  // Where the stages read the samples from.
  const SampleStore& samples() const {
    if (shard) return *shard;
    if (texel_stream) return *texel_stream;
    if (sample_file) return *sample_file;
    return cache;
  }
  SamplingStats stats;

  SampledSession();
  ~SampledSession();
  SampledSession(const SampledSession&) = delete;
  SampledSession& operator=(const SampledSession&) = delete;
};

using StageProgress = std::function<void(const std::string& stage, size_t done, size_t total)>;

// Loads, validates and samples the session. Errors name the file: a missing
// or damaged image, a size that does not match the camera, a view that sees
// no texel, a session that is not an image session.
// `threads`: worker threads (0: all cores).
// With a `cluster` of more than one process, each samples only its share
// of the faces (balanced by the grid points each face is turned towards).
Result<std::unique_ptr<SampledSession>> sample_session(const std::filesystem::path& dir, const SamplingOptions& options,
                                                       int threads, const StageProgress& progress = {},
                                                       const Cluster* cluster = nullptr);

}  // namespace wtex::encoder
