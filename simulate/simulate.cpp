#include "simulate/simulate.h"

#include <bit>
#include <chrono>
#include <cstdio>
#include <future>
#include <memory>

#include "common/cli/json_stamp.h"
#include "common/core/atomic_file.h"
#include "common/core/parallel.h"
#include "common/session/session_io.h"
#include "simulate/camera_rig.h"
#include "simulate/ground_truth.h"
#include "simulate/image_renderer.h"
#include "simulate/primitives.h"
#include "simulate/progress.h"
#include "common/raycast/raycaster.h"
#include "simulate/sensor.h"
#include "simulate/surface.h"
#include "simulate/texel_renderer.h"

namespace wtex::sim {

static_assert(std::endian::native == std::endian::little, "the .npy tensor is streamed as little-endian float32");

std::string image_file_name(size_t shot, size_t pol, int bit_depth) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "images/shot_%04zu_p%zu.%s", shot, pol, bit_depth == 32 ? "exr" : "png");
  return buf;
}

namespace {

// Waits for every pending write; returns the first error.
Status wait_for_writes(std::vector<std::future<Status>>& pending) {
  Status first = ok_status();
  for (auto& f : pending) {
    Status r = f.get();
    if (!r.ok() && first.ok()) first = r;
  }
  pending.clear();
  return first;
}

// What every stage of one run needs.
struct Run {
  const Scene& scene;
  const SimulateOptions& options;
  SimulateStats& stats;
  int threads;
  std::chrono::steady_clock::time_point start;

  SessionWriter::Options writer_options() const {
    SessionWriter::Options o;
    o.overwrite = options.overwrite;
    return o;
  }
  // Records the total time and writes simulate_stats.json into the session.
  Status write_stats(SessionWriter& writer) const {
    stats.total_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    auto p = writer.path_for(kStatsFileName);
    if (!p.ok()) return p.error();
    nlohmann::json j = stats.to_json();
    cli::stamp_json(j, "wtex-simulate-stats", 1, "wtex-simulate");
    return write_file_atomic(p.value(), j.dump(2) + "\n");
  }
};

Status simulate_texel_session(const Run& run) {
  const Scene& scene = run.scene;
  auto writer = SessionWriter::begin(run.options.out_dir, run.writer_options());
  if (!writer.ok()) return writer.error();
  Session session;
  session.kind = SessionKind::Texel;
  session.lights.push_back(session_light(scene.lights[0]));
  Progress progress("simulate", texel_progress_steps(scene), run.options.quiet, "light-azimuth slices");
  WTEX_TRY(render_texel_session(scene, writer.value(), session, run.stats, run.threads, run.options.seed, progress));
  GroundTruth truth;
  {
    StageTimer timer(run.stats, "write");
    WTEX_TRY(write_ground_truth_maps(scene, nullptr, writer.value(), truth, scene.rig.texel.patch_width,
                                     scene.rig.texel.patch_height));
  }
  session.ground_truth = truth;
  session.calibration = base_calibration(scene, run.options.seed);
  session.calibration["texel_layout"] =
      "texels.npy axes: light_azimuth, light_zenith, view_azimuth, view_zenith, polarizer, height, width, channel; "
      "patch normal +z, zenith from +z, azimuth from +x towards +y (degrees)";
  WTEX_TRY(run.write_stats(writer.value()));
  return writer.value().finish(session);
}

// Loads or builds the mesh and checks it can carry the material. Errors name
// the scene file and field.
Result<Mesh> load_scene_mesh(const Scene& scene, SimulateStats& stats) {
  const MeshSpec& mspec = *scene.mesh;
  Result<Mesh> mesh_r = [&] {
    StageTimer timer(stats, "load_mesh");
    return build_scene_mesh(mspec, scene.material.albedo.from_texture);
  }();
  if (!mesh_r.ok())
    return make_error(mesh_r.error().code(), scene.file.string() + ": mesh" +
                                                 (mspec.kind == MeshKind::Gltf ? ".gltf" : "") + ": " +
                                                 mesh_r.error().detail());
  const Mesh& mesh = mesh_r.value();
  const std::string mesh_name = mspec.kind == MeshKind::Gltf ? mspec.gltf.string() : "built-in primitive";
  if (scene.material.albedo.from_texture && !mesh.base_color)
    return make_error(ErrorCode::InvalidArgument, scene.file.string() +
                                                      ": material.albedo.source: 'texture' but mesh '" + mesh_name +
                                                      "' has no base-colour texture");
  if (!mesh.has_texcoords() && (scene.material.specular.model == SpecularModel::Ward ||
                                scene.material.specular.roughness_map || scene.material.specular.ks_map ||
                                !scene.material.albedo.from_texture))
    return make_error(ErrorCode::InvalidArgument,
                      scene.file.string() + ": mesh: '" + mesh_name +
                          "' has no texture coordinates, which procedural albedo, roughness and ks maps and Ward tangents need");
  return mesh_r;
}

// Image rigs: ray-cast every shot, compose the polarizer images, apply the
// sensor effects and write them. Shots of one view are consecutive, so the
// primary rays of a view are traced once for all its lights.
// The lights of one shot in object coordinates (camera-frame lamps follow
// the camera of the shot's view).
std::vector<ShadingLight> shot_lights(const RigLayout& layout, const Shot& shot, const ViewGeometry& geometry) {
  std::vector<ShadingLight> lights;
  for (int li : shot.lights) {
    const PointLight& l = layout.lights[static_cast<size_t>(li)];
    ShadingLight s;
    const glm::dvec4 p(l.position, 1.0);
    s.position = l.frame == LightFrame::Camera ? glm::vec3(geometry.camera_to_object * p) : glm::vec3(l.position);
    s.intensity = glm::vec3(l.intensity);
    s.inverse_square = l.falloff == LightFalloff::InverseSquare;
    lights.push_back(s);
  }
  return lights;
}

// Polarizer p's image of a shot: the polarizer, then each effect the scene
// asks for, in the order a camera applies them (exposure, noise, response,
// clipping). The noise-free image goes to ground truth when asked for.
Status polarizer_image(const Run& run, const ShotRadiance& radiance, size_t shot_i, size_t p, SessionWriter& writer,
                       GroundTruth& truth, nlohmann::json& responses, ImageF& image) {
  const Scene& scene = run.scene;
  const EffectsSpec& fx = scene.effects;
  SimulateStats& stats = run.stats;
  const size_t image_key = shot_i * scene.polarizer_deg.size() + p;
  {
    StageTimer timer(stats, "effect.polarizer");
    compose_polarized(radiance, scene.camera.width, scene.camera.height, scene.polarizer_deg[p], fx.extinction_ratio,
                      image);
  }
  if (fx.exposure) {
    StageTimer timer(stats, "effect.exposure");
    scale_image(image, fx.exposure->scale);
  }
  if (scene.output.noise_free_images) {
    StageTimer timer(stats, "write");
    const std::string nf = "ground_truth/noise_free/shot_" + std::to_string(shot_i) + "_p" + std::to_string(p) + ".exr";
    WTEX_TRY(writer.write_image_file(nf, image));
    truth.noise_free_images.push_back(nf);
  }
  if (fx.noise) {
    StageTimer timer(stats, "effect.noise");
    add_sensor_noise(image, *fx.noise, run.options.seed, image_key, run.threads);
  }
  if (fx.camera_response) {
    StageTimer timer(stats, "effect.camera_response");
    const ResponseCurve curve = draw_response_curve(*fx.camera_response, run.options.seed, image_key);
    apply_response_curve(image, curve, fx.exposure ? fx.exposure->saturation : 1.0);
    responses.push_back({{"image", image_key}, {"gamma", curve.gamma}, {"gain", curve.gain}});
  }
  if (fx.exposure) {
    StageTimer timer(stats, "effect.exposure");
    saturate_image(image, fx.exposure->saturation);
  }
  return ok_status();
}

// The session's record of polarizer image p of a shot.
ImageEntry image_entry(const Scene& scene, const Shot& shot, size_t shot_i, size_t p) {
  const EffectsSpec& fx = scene.effects;
  const int bit_depth = fx.exposure ? fx.exposure->bit_depth : 32;
  ImageEntry entry;
  entry.file = image_file_name(shot_i, p, bit_depth);
  entry.indices = shot.indices;
  entry.polarizer_deg = scene.polarizer_deg[p];
  entry.exposure = fx.exposure ? fx.exposure->scale : 1.0;
  entry.view = static_cast<int>(shot.view);
  entry.lights = shot.lights;
  entry.format = bit_depth == 32 ? ImageFileFormat::Exr : ImageFileFormat::Png;
  entry.bit_depth = bit_depth;
  entry.transfer = fx.exposure && fx.exposure->transfer == "srgb" ? TransferFunction::Srgb : TransferFunction::Linear;
  return entry;
}

// What the effects drew (true poses, response curves) and the exposure, in
// the session's calibration block.
void record_effects_calibration(const EffectsSpec& fx, const nlohmann::json& true_poses, const nlohmann::json& responses,
                                nlohmann::json& calibration) {
  if (fx.pose_jitter) {
    calibration["pose_jitter"] = {{"rotation_deg", fx.pose_jitter->rotation_deg},
                                  {"translation", fx.pose_jitter->translation},
                                  {"true_poses", true_poses}};
  }
  if (fx.camera_response) calibration["camera_response"] = responses;
  if (fx.exposure)
    calibration["exposure"] = {{"scale", fx.exposure->scale},
                               {"saturation", fx.exposure->saturation},
                               {"bit_depth", fx.exposure->bit_depth},
                               {"transfer", fx.exposure->transfer}};
}

// The primary rays of a view, from its pose (jittered when the scene asks:
// the true pose goes to the calibration record).
Status trace_view(const Run& run, const RigLayout& layout, size_t view, ImageRenderer& renderer, ViewGeometry& geometry,
                  nlohmann::json& true_poses) {
  auto pose = view_pose(layout.camera, view);
  if (!pose.ok()) return pose.error();
  glm::dmat4 true_pose = pose.value();
  if (const auto& jitter = run.scene.effects.pose_jitter) {
    true_pose = jitter_pose(true_pose, *jitter, run.options.seed, view);
    true_poses.push_back(pose_json(true_pose));
  }
  renderer.trace_primary(true_pose, geometry);
  return ok_status();
}

// Encoding (EXR zip / PNG deflate) and the fsync of each atomic write
// dominate the run time, so a shot's images are written on background
// threads while the next shot renders. At most one shot is in flight: this
// waits for the previous one first.
Status queue_shot_writes(SessionWriter& writer, const std::vector<ImageEntry>& entries, std::vector<ImageF> images,
                         std::vector<std::future<Status>>& pending) {
  WTEX_TRY(wait_for_writes(pending));
  auto dir = writer.path_for(entries[0].file);  // creates images/ before the writers run
  if (!dir.ok()) return dir.error();
  auto batch = std::make_shared<std::pair<std::vector<ImageEntry>, std::vector<ImageF>>>(entries, std::move(images));
  for (size_t p = 0; p < entries.size(); ++p)
    pending.push_back(
        std::async(std::launch::async, [&writer, batch, p] { return writer.add_image(batch->first[p], batch->second[p]); }));
  return ok_status();
}

Status simulate_image_session(const Run& run) {
  const Scene& scene = run.scene;
  const SimulateOptions& options = run.options;
  SimulateStats& stats = run.stats;
  const int threads = run.threads;
  Result<Mesh> mesh_r = load_scene_mesh(scene, stats);
  if (!mesh_r.ok()) return mesh_r.error();
  const Mesh& mesh = mesh_r.value();

  auto writer_r = SessionWriter::begin(options.out_dir, run.writer_options());
  if (!writer_r.ok()) return writer_r.error();
  SessionWriter& writer = writer_r.value();

  Result<raycast::Raycaster> rc = [&] {
    StageTimer timer(stats, "bvh");
    return raycast::Raycaster::build(mesh);
  }();
  if (!rc.ok()) return rc.error();
  const SurfaceTables tables = build_surface_tables(mesh);
  const Bounds bounds = compute_bounds(mesh);
  // Secondary-ray offset: 1e-4 of the object size, far above fp32 rounding of
  // positions yet far below any feature that casts a shadow.
  const float eps = std::max(1e-4f * glm::length(bounds.max - bounds.min), 1e-7f);

  const RigLayout layout = build_rig_layout(scene);
  Session session;
  session.kind = SessionKind::Image;
  session.mesh_file = kSessionMeshFile;
  session.camera = layout.camera;
  session.lights = layout.lights;
  session.axes = layout.axes;
  session.calibration = base_calibration(scene, options.seed);

  ImageRenderer renderer(scene, mesh, rc.value(), tables, stats, threads, options.seed, eps);
  const EffectsSpec& fx = scene.effects;
  const int width = scene.camera.width, height = scene.camera.height;
  const size_t n_pol = scene.polarizer_deg.size();
  Progress progress("simulate", layout.shots.size() * n_pol, options.quiet);

  ViewGeometry geometry;
  size_t cached_view = static_cast<size_t>(-1);
  nlohmann::json true_poses = nlohmann::json::array();
  nlohmann::json responses = nlohmann::json::array();
  ShotRadiance radiance;
  std::vector<std::future<Status>> pending;
  // Every return path below waits for in-flight writes before the writer
  // (and its temporary folder) can go away.
  struct WaitOnExit {
    std::vector<std::future<Status>>& p;
    ~WaitOnExit() {
      for (auto& f : p)
        if (f.valid()) f.wait();
    }
  } wait_on_exit{pending};
  GroundTruth truth;

  for (size_t shot_i = 0; shot_i < layout.shots.size(); ++shot_i) {
    const Shot& shot = layout.shots[shot_i];
    if (shot.view != cached_view) {
      WTEX_TRY(trace_view(run, layout, shot.view, renderer, geometry, true_poses));
      cached_view = shot.view;
    }
    renderer.render_shot(geometry, shot_lights(layout, shot, geometry), shot_i, radiance);
    if (fx.supersampling) {
      StageTimer timer(stats, "effect.supersampling");
      box_filter_radiance(radiance, width, height, fx.supersampling->per_axis);
    }

    std::vector<ImageF> images(n_pol);
    std::vector<ImageEntry> entries(n_pol);
    for (size_t p = 0; p < n_pol; ++p) {
      WTEX_TRY(polarizer_image(run, radiance, shot_i, p, writer, truth, responses, images[p]));
      entries[p] = image_entry(scene, shot, shot_i, p);
    }
    {
      StageTimer timer(stats, "write");
      WTEX_TRY(queue_shot_writes(writer, entries, std::move(images), pending));
    }
    for (size_t p = 0; p < n_pol; ++p) {
      session.images.push_back(entries[p]);
      ++stats.images;
      stats.pixels += static_cast<uint64_t>(width) * static_cast<uint64_t>(height);
      progress.advance();
    }
  }

  {
    StageTimer timer(stats, "write");
    WTEX_TRY(wait_for_writes(pending));
    WTEX_TRY(writer.write_mesh(kSessionMeshFile, mesh));
    WTEX_TRY(write_ground_truth_maps(scene, &mesh, writer, truth, 0, 0));
  }
  session.ground_truth = truth;
  record_effects_calibration(fx, true_poses, responses, session.calibration);
  WTEX_TRY(run.write_stats(writer));
  return writer.finish(session);
}

}  // namespace

Status simulate(const Scene& scene, const SimulateOptions& options, SimulateStats& stats) {
  const int threads = options.threads > 0 ? options.threads : default_thread_count();
  stats.threads = threads;
  stats.seed = options.seed;
  const Run run{scene, options, stats, threads, std::chrono::steady_clock::now()};
  return scene.rig.kind == RigKind::TexelGrid ? simulate_texel_session(run) : simulate_image_session(run);
}

}  // namespace wtex::sim
