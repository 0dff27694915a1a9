#include "encoder/core/session_sampling.h"

#include <chrono>
#include <limits>
#include <mutex>
#include <optional>

#include <glm/geometric.hpp>

#include "common/core/parallel.h"
#include "common/core/progress_bar.h"
#include "common/session/session_io.h"
#include "encoder/core/disk_sample_store.h"
#include "encoder/core/shadow_masks.h"
#include "encoder/core/shard_sample_store.h"
#include "encoder/core/texel_density.h"
#include "encoder/core/texel_session.h"
#include "common/raycast/raycaster.h"

namespace wtex::encoder {

namespace fs = std::filesystem;

SampledSession::SampledSession() = default;
SampledSession::~SampledSession() = default;

namespace {

// One stage's (done, total) reports, for a ProgressCounter.
ProgressCounter::Report stage_reporter(const StageProgress& progress, const char* stage) {
  if (!progress) return {};
  return [progress, stage](size_t done, size_t total) { progress(stage, done, total); };
}

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

Status load_images(SampledSession& s, int threads, const StageProgress& progress) {
  s.images.resize(s.session.images.size());
  ProgressCounter counter(s.images.size(), stage_reporter(progress, "load images"));
  WTEX_TRY(wtex::parallel_for_status(
      s.images.size(),
      [&](size_t b, size_t e) -> Status {
        for (size_t i = b; i < e; ++i) {
          auto img = load_session_image(s.session, i);
          if (!img.ok()) return img.error();
          s.images[i] = std::move(img.value());
          counter.add();
        }
        return ok_status();
      },
      threads));
  counter.finish();
  return ok_status();
}


// Whether the samples go to a file: forced, or (auto) when the cache's upper
// bound (every texel seen from every grid point) exceeds the limit.
bool samples_on_disk(size_t texels, size_t grid_points, const SamplingOptions& o) {
  if (o.sample_store != SampleStorage::Auto) return o.sample_store == SampleStorage::Disk;
  const uint64_t bound = static_cast<uint64_t>(texels) * grid_points * sizeof(CachedSample);
  return bound > kSampleMemoryLimit;
}

// One side for every face, or (auto) each face's from its largest footprint
// in the session's views.
Result<AtlasLayout> session_atlas(const SampledSession& s, const SamplingOptions& o, int threads) {
  if (!o.patch_sides.empty()) {
    if (o.patch_sides.size() != s.mesh.triangle_count())
      return make_error(ErrorCode::InvalidData, s.session.dir.string() + ": the mesh has " +
                                                    std::to_string(s.mesh.triangle_count()) + " faces, not the " +
                                                    std::to_string(o.patch_sides.size()) + " given patch sides");
    return make_atlas_layout(o.patch_sides);
  }
  if (o.texel_density == TexelDensity::Fixed) return make_atlas_layout(s.mesh.triangle_count(), o.patch_size);
  const std::vector<double> footprints =
      face_footprints_px(s.mesh, s.session.camera->intrinsics, all_view_poses(*s.session.camera), threads);
  return make_atlas_layout(auto_patch_sides(footprints, o.texels_per_pixel));
}

// Creates the disk store when it is the one to use: before the images load,
// so that an unusable temporary folder fails at once.
Status open_sample_store(SampledSession& s, const SamplingOptions& o) {
  const size_t faces = s.mesh.triangle_count();
  if (!samples_on_disk(s.geometry.atlas.texel_count(), s.grid.size(), o)) return ok_status();
  std::error_code ec;
  const fs::path tmp = fs::temp_directory_path(ec);
  if (ec)
    return make_error(ErrorCode::Io, "the temporary folder for the sample store ($TMPDIR, else /tmp): " +
                                         ec.message() + " (set TMPDIR to a writable folder, or --sample-store memory)");
  auto store = DiskSampleStore::create(tmp, faces);
  if (!store.ok()) return store.error();
  s.sample_file = std::move(store.value());
  return ok_status();
}

// Samples the faces of this process's share into the disk store when there
// is one, else the cache; returns the number of valid samples per grid point.
Result<std::vector<uint64_t>> sample_faces(SampledSession& s, const SamplingOptions& o, int threads,
                                           const StageProgress& progress) {
  const size_t faces = s.geometry.atlas.faces;
  DiskSampleStore* disk = s.sample_file.get();
  if (!disk) s.cache.faces.assign(faces, {});
  SamplerCounters counters;
  std::mutex merge;
  std::vector<uint64_t> per_point(s.grid.size(), 0);
  const FaceShare share = s.share;
  ProgressCounter sampled(share.count(), stage_reporter(progress, "sample+separate"));
  WTEX_TRY(wtex::parallel_for_status(
      share.count(),
      [&](size_t b, size_t e) -> Status {
        FaceSamples fs;
        std::vector<CachedSample> slot;
        std::vector<uint64_t> seen(s.grid.size(), 0);
        for (size_t f = share.first + b; f < share.first + e; ++f) {
          sample_face(s.setup, f, o.shadow_test, fs, counters);
          std::vector<CachedSample>& out = disk ? slot : s.cache.faces[f];
          cache_face_samples(fs, out);
          for (const CachedSample& c : out) ++seen[c.grid];
          if (disk) WTEX_TRY(disk->write_face(f, slot));
          sampled.add();
        }
        const std::lock_guard<std::mutex> lock(merge);
        for (size_t g = 0; g < seen.size(); ++g) per_point[g] += seen[g];
        return ok_status();
      },
      threads));
  sampled.finish();
  s.stats.shadow_rays += counters.shadow_rays;
  s.stats.saturated_samples = counters.saturated_samples;
  s.stats.depth_edge_samples = counters.depth_edge_samples;
  return per_point;
}

// How many grid points each face is turned towards: the share's estimate
// of its valid samples, before any is taken.
std::vector<uint64_t> face_weights(const SampledSession& s) {
  std::vector<uint64_t> points_per_view(s.setup.view_centres.size(), 0);
  for (const GridPoint& g : s.grid.points) ++points_per_view[g.view];
  std::vector<uint64_t> w(s.geometry.atlas.faces, 0);
  for (size_t f = 0; f < w.size(); ++f) {
    const glm::vec3 c = (s.mesh.positions[s.mesh.indices[3 * f]] + s.mesh.positions[s.mesh.indices[3 * f + 1]] +
                         s.mesh.positions[s.mesh.indices[3 * f + 2]]) / 3.0f;
    for (size_t v = 0; v < points_per_view.size(); ++v)
      if (glm::dot(s.geometry.face_normal[f], s.setup.view_centres[v] - c) > 0) w[f] += points_per_view[v];
  }
  return w;
}

// After sampling with several processes: every process's face flags, valid
// samples and counters, and the per-point counts summed over them.
Status gather_shares(SampledSession& s, std::vector<uint64_t>& per_point) {
  const Cluster& cluster = *s.cluster;
  const SampleStore& local = s.samples();
  std::vector<uint8_t> mine(s.share.count());
  for (size_t f = s.share.first; f < s.share.last; ++f) mine[f - s.share.first] = local.face_observed(f) ? 1 : 0;
  auto observed = allgather_values(cluster, mine, "observed faces");
  if (!observed.ok()) return observed.error();
  if (observed->size() != s.geometry.atlas.faces)
    return make_error(ErrorCode::InvalidData, "the processes' shares do not cover the faces");
  auto points = allreduce_sum(cluster, per_point, "samples per grid point");
  if (!points.ok()) return points.error();
  per_point = std::move(points.value());
  auto sums = allreduce_sum(cluster, {local.valid_samples(), s.stats.saturated_samples, s.stats.depth_edge_samples},
                            "sample counts");
  if (!sums.ok()) return sums.error();
  s.stats.saturated_samples = (*sums)[1];
  s.stats.depth_edge_samples = (*sums)[2];
  s.shard = std::make_unique<ShardSampleStore>(local, std::move(observed.value()), (*sums)[0]);
  return ok_status();
}

Status check_every_point_sees(const SampledSession& s, const fs::path& dir, const std::vector<uint64_t>& per_point) {
  if (s.samples().valid_samples() == 0)
    return make_error(ErrorCode::InvalidData, dir.string() + ": no texel of the mesh is visible in any image");
  // A grid point that sees nothing means a wrong pose or an empty image:
  // refuse it rather than silently filling the whole view from neighbours.
  for (size_t g = 0; g < per_point.size(); ++g)
    if (per_point[g] == 0) {
      const std::string file = s.session.images[s.grid.points[g].images.front()].file;
      return make_error(ErrorCode::InvalidData, (dir / file).string() + " (grid point " + std::to_string(g) + ", view " +
                                                    std::to_string(s.grid.points[g].view) +
                                                    "): no texel of the mesh is visible; check the camera pose");
    }
  return ok_status();
}

}  // namespace

Result<std::unique_ptr<SampledSession>> sample_session(const fs::path& dir, const SamplingOptions& o, int threads,
                                                       const StageProgress& progress, const Cluster* cluster) {
  auto out = std::make_unique<SampledSession>();
  SampledSession& s = *out;
  if (cluster && cluster->size() > 1) s.cluster = cluster;
  auto t0 = std::chrono::steady_clock::now();
  auto loaded = load_session(dir);
  if (!loaded.ok()) return loaded.error();
  s.session = std::move(loaded.value());
  const std::string json_path = (dir / kSessionFileName).string();
  if (o.holdout.enabled()) {
    auto kept = holdout_training_session(s.session, o.holdout, json_path);
    if (!kept.ok()) return kept.error();
    s.session = std::move(kept.value());
  }
  if (s.session.kind == SessionKind::Texel) {
    if (o.texel_density == TexelDensity::Auto)
      return make_error(ErrorCode::Unsupported, json_path + ": a texel session is one square patch; "
                                                            "--texel-density auto needs camera views (use -m)");
    if (s.cluster)
      return make_error(ErrorCode::Unsupported, json_path + ": a texel session is encoded by one process, not " +
                                                    std::to_string(s.cluster->size()) + " (run it without mpirun)");
    WTEX_TRY(prepare_texel_session(s, o, threads));
    s.stats.load_seconds = seconds_since(t0);
    if (progress) progress("sample+separate", 1, 1);
    return out;
  }
  auto mesh = load_session_mesh(s.session);
  if (!mesh.ok()) return mesh.error();
  s.mesh = std::move(mesh.value());
  auto grid = build_capture_grid(s.session, json_path);
  if (!grid.ok()) return grid.error();
  s.grid = std::move(grid.value());
  auto atlas = session_atlas(s, o, threads);
  if (!atlas.ok()) return atlas.error();
  s.geometry = compute_texel_geometry(s.mesh, atlas.value());
  s.density = s.geometry.atlas.mixed() ? TexelDensity::Auto : o.texel_density;
  WTEX_TRY(open_sample_store(s, o));
  WTEX_TRY(load_images(s, threads, progress));
  s.stats.load_seconds = seconds_since(t0);

  t0 = std::chrono::steady_clock::now();
  // One step: the depth and shadow maps report no finer progress, but the
  // stage's line shows that they run and how long they took.
  if (progress) progress("depth+shadow maps", 0, 1);
  auto rc = raycast::Raycaster::build(s.mesh);
  if (!rc.ok()) return rc.error();
  s.raycaster = std::make_unique<raycast::Raycaster>(std::move(rc.value()));
  s.setup.grid = &s.grid;
  s.setup.geometry = &s.geometry;
  s.setup.images = &s.images;
  WTEX_TRY(fill_sampler_views(s.session, s.grid, s.setup));
  const Bounds bb = compute_bounds(s.mesh);
  // Offsetting rays by 1e-5 of the object keeps them off their own triangle
  // in fp32 without skipping real occluders.
  s.setup.ray_offset = std::max(1e-6f, 1e-5f * glm::length(bb.max - bb.min));
  const raycast::Raycaster* r = s.raycaster.get();
  s.setup.occluded = [r](const glm::vec3& org, const glm::vec3& d, float tmax) { return r->occluded(org, d, 0.0f, tmax); };
  s.depth = render_depth_maps(s.session.camera->intrinsics, s.setup.view_poses,
                              [r](const glm::vec3& org, const glm::vec3& d) {
                                const raycast::RayHit h = r->intersect(org, d, 0.0f, std::numeric_limits<float>::infinity());
                                RayHitInfo info;
                                if (h.hit) info = {h.t, h.triangle};
                                else info.t = std::numeric_limits<float>::infinity();
                                return info;
                              },
                              threads, &bb, &s.stats.depth_rays);
  s.setup.depth = &s.depth;
  if (o.shadow_test) {
    s.shadow_masks = std::make_unique<ShadowMasks>(render_shadow_masks(s.setup, s.grid, s.depth, threads));
    s.setup.shadow_masks = s.shadow_masks.get();
    s.stats.shadow_rays += s.shadow_masks->rays;
  }
  s.setup.depth_tolerance_px = o.depth_tolerance_px;
  s.setup.min_cos_view = o.min_cos_view;
  s.stats.depth_seconds = seconds_since(t0);
  if (progress) progress("depth+shadow maps", 1, 1);

  t0 = std::chrono::steady_clock::now();
  s.share = {0, s.geometry.atlas.faces};
  if (s.cluster) s.share = share_faces(face_weights(s), s.cluster->size())[static_cast<size_t>(s.cluster->rank())];
  auto per_point = sample_faces(s, o, threads, progress);
  if (!per_point.ok()) return per_point.error();
  if (s.cluster) WTEX_TRY(gather_shares(s, per_point.value()));
  s.stats.sample_seconds = seconds_since(t0);
  WTEX_TRY(check_every_point_sees(s, dir, per_point.value()));
  return out;
}

}  // namespace wtex::encoder
