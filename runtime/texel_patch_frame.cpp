#include "runtime/texel_patch_frame.h"

#include <cmath>
#include <numbers>

#include "common/decode/decoded_parameters.h"
#include "common/decode/point_light_shading.h"

namespace wtex::runtime {

namespace {
using V3 = std::array<double, 3>;

// The encoder's convention for texel sessions (encoder/core/texel_stream.cpp):
// zenith from +z, azimuth from +x towards +y.
V3 direction(double zenith_deg, double azimuth_deg) {
  const double t = zenith_deg * std::numbers::pi / 180.0, p = azimuth_deg * std::numbers::pi / 180.0;
  return {std::sin(t) * std::cos(p), std::sin(t) * std::sin(p), std::cos(t)};
}

// A camera 2 units along +z looking at the patch (OpenCV axes): it only
// drives the Viewer's decode; the frame is composed from the atlas.
ViewSetup decode_only_view(const container::ContainerView& c, const TexelView& v) {
  ViewSetup s;
  const double m = c.atlas.patch_size;
  s.pose = {1, 0, 0, -0.5, 0, -1, 0, 0.5, 0, 0, -1, 2, 0, 0, 0, 1};
  s.width = s.height = uint32_t(m);
  s.fx = s.fy = 2 * m;
  s.cx = s.cy = m / 2;
  s.camera_position = {0.5, 0.5, 2};
  s.near_plane = 0.1;
  s.far_plane = 10;
  s.weights = v.weights;
  s.axis_positions = v.axis_positions;
  s.lights = {{v.light_direction, v.light_intensity}};
  return s;
}
}  // namespace

bool is_texel_container(const container::ContainerView& c) {
  const auto& e = c.metadata.extra;
  return e.is_object() && e.contains("session_kind") && e["session_kind"] == "texel";
}

Result<TexelView> texel_view(const container::ContainerView& c, const decode::AxisPositions& at) {
  const auto& axes = c.metadata.sampling_axes;
  TexelView v;
  for (const auto& a : axes) v.axis_positions.push_back(a.values.empty() ? 0.0 : a.values.front());
  WTEX_TRY(decode::apply_axis_positions(axes, at, v.axis_positions));
  double light_az = 0, light_zen = 0, view_az = 0, view_zen = 0;  // an axis the container lacks is 0°
  for (size_t a = 0; a < axes.size(); ++a) {
    const std::string& n = axes[a].name;
    double* slot = n == "light_azimuth"  ? &light_az
                   : n == "light_zenith" ? &light_zen
                   : n == "view_azimuth" ? &view_az
                   : n == "view_zenith"  ? &view_zen
                                         : nullptr;
    if (!slot)
      return make_error(ErrorCode::InvalidData, "texel-session axis '" + n +
                                                    "' is not one of light_azimuth, light_zenith, view_azimuth, "
                                                    "view_zenith");
    *slot = v.axis_positions[a];
  }
  v.light_direction = direction(light_zen, light_az);
  v.view_direction = direction(view_zen, view_az);
  const auto& lights = c.metadata.extra.value("lights", nlohmann::json::array());
  if (lights.is_array() && !lights.empty() && lights[0].contains("intensity"))
    for (int k = 0; k < 3; ++k) v.light_intensity[k] = lights[0]["intensity"][k].get<double>();
  auto w = decode::interpolation_weights(axes, v.axis_positions);
  if (!w) return w.error();
  v.weights = std::move(w.value());
  return v;
}

Result<ImageF> render_texel_patch(Viewer& viewer, const TexelView& view, uint32_t width, uint32_t height,
                                  FrameTimings* timings) {
  const container::ContainerView& c = viewer.container();
  const uint32_t m = c.atlas.patch_size, W = c.atlas.width, H = c.atlas.height;
  if (c.atlas.face_count() != 1 || m == 0)
    return make_error(ErrorCode::InvalidData, "a texel-session container holds one patch");
  const RenderMode mode = viewer.mode();
  const bool residual = c.coefficients && (mode == RenderMode::Full || mode == RenderMode::Residual);
  std::vector<float> atlas;
  if (timings) *timings = FrameTimings{};
  if (residual) {
    auto t = viewer.render(decode_only_view(c, view));
    if (!t) return t.error();
    if (timings) *timings = t.value();
    auto r = viewer.read_residual_atlas();
    if (!r) return r.error();
    atlas = std::move(r.value());
  }
  decode::AlbedoAtlas albedo;
  if (c.diffuse) {
    auto a = decode::decode_albedo(*c.diffuse);
    if (!a) return a.error();
    albedo = std::move(a.value());
  }
  const decode::Lobe lobe = c.specular ? decode::decode_lobe(*c.specular) : decode::Lobe{};
  const auto& L = view.light_direction;
  const auto& I = view.light_intensity;
  const decode::ShadingLight light{glm::vec3(L[0], L[1], L[2]), glm::vec3(I[0], I[1], I[2])};
  const glm::vec3 v(view.view_direction[0], view.view_direction[1], view.view_direction[2]);
  const container::PatchOrigin o = c.atlas.origins[0];
  ImageF patch{int(m), int(m), 3};
  for (uint32_t y = 0; y < m; ++y)
    for (uint32_t x = 0; x < m; ++x) {
      const glm::vec3 kd = albedo.rgb.empty() ? glm::vec3(0.0f)
                                              : glm::vec3(albedo.at(o.x + x, o.y + y, 0), albedo.at(o.x + x, o.y + y, 1),
                                                          albedo.at(o.x + x, o.y + y, 2));
      const decode::PointReflection r =
          decode::reflect_point_lights(glm::vec3(0.0f), glm::vec3(0, 0, 1), v, kd, lobe, {&light, 1});
      for (int k = 0; k < 3; ++k) {
        const float res = residual ? atlas[(size_t(k) * H + (o.y + y)) * W + (o.x + x)] : 0.0f;
        const float value = mode == RenderMode::Diffuse    ? r.diffuse[k]
                            : mode == RenderMode::Specular ? r.specular[k]
                            : mode == RenderMode::Model    ? r.diffuse[k] + r.specular[k]
                            : mode == RenderMode::Residual ? 0.5f + res
                                                           : r.diffuse[k] + r.specular[k] + res;
        patch.at(int(x), int(y), k) = value;
      }
    }
  ImageF out{int(width), int(height), 3};
  for (uint32_t y = 0; y < height; ++y)
    for (uint32_t x = 0; x < width; ++x)
      for (int k = 0; k < 3; ++k)
        out.at(int(x), int(y), k) = patch.at(int(uint64_t(x) * m / width), int(uint64_t(y) * m / height), k);  // width, height >= 1
  return out;
}

}  // namespace wtex::runtime
