// wavetex::Object: the public face of the container reader and the CPU
// decoder (sdk/include/wavetex/wavetex.h).
#include <cstdio>

#include "common/container/container_reader.h"
#include "common/decode/decoded_parameters.h"
#include "common/decode/view_interpolation.h"
#include "runtime/cpu_reference_renderer.h"
#include "runtime/view_setup.h"
#include "sdk/sdk_internal.h"

namespace wavetex {

struct Object::Impl {
  wtex::container::Container container;
  ObjectInfo info;
};

namespace {

Lobe public_lobe(const wtex::container::ContainerView& c) {
  Lobe out;
  if (!c.specular) return out;
  const wtex::decode::Lobe l = wtex::decode::decode_lobe(*c.specular);
  out.present = l.model != wtex::container::SpecularModel::None;
  for (int k = 0; k < 3; ++k) out.ks[k] = l.ks[k];
  out.sigma = l.sigma;
  return out;
}

ObjectInfo describe(const wtex::container::ContainerView& c) {
  ObjectInfo i;
  i.method = c.metadata.method;
  i.vertex_count = c.mesh.vertex_count;
  i.face_count = c.mesh.face_count();
  i.atlas_width = c.atlas.width;
  i.atlas_height = c.atlas.height;
  i.patch_size = c.atlas.patch_size;
  // Containers without a recorded camera have no captured views to name.
  auto cam = wtex::decode::captured_camera(c.metadata.extra);
  i.view_count = cam.ok() ? static_cast<uint32_t>(cam->poses.size()) : 0;
  i.has_albedo = c.diffuse.has_value();
  i.has_residual = c.coefficients.has_value();
  i.lobe = public_lobe(c);
  return i;
}

// The camera, lights and residual blend of captured view `view`; errors name the file.
wtex::runtime::ViewSetup captured_setup(const wtex::container::Container& c, uint32_t view, uint32_t width,
                                        uint32_t height) {
  wtex::runtime::ViewRequest request;
  request.view_index = view;
  request.width = width;
  request.height = height;
  auto s = wtex::runtime::setup_view(c.view(), request);
  if (!s.ok()) throw Error(c.name() + ": " + s.error().message());
  return std::move(s.value());
}

// (0, 1]: the share of each block's entries a decode keeps.
void check_budget(const std::string& file, double budget) {
  if (!(budget > 0.0 && budget <= 1.0))
    throw Error(file + ": budget " + std::to_string(budget) + " is not in (0, 1]");
}

}  // namespace

const char* version() { return WAVETEX_VERSION; }

Object::Object(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
Object::~Object() = default;
Object::Object(Object&&) noexcept = default;
Object& Object::operator=(Object&&) noexcept = default;

Object Object::open(const std::filesystem::path& path) {
  auto impl = std::make_unique<Impl>();
  impl->container = detail::take(wtex::container::read_container(path));
  if (auto one = wtex::container::require_one_patch_side(impl->container->atlas, path.string(), "the SDK"); !one)
    throw Error(one.error().message());
  impl->info = describe(impl->container.view());
  return Object(std::move(impl));
}

const ObjectInfo& Object::info() const { return impl_->info; }

Image Object::albedo_atlas() const {
  const auto& c = impl_->container;
  if (!c->diffuse) throw Error(c.name() + ": no diffuse section (method " + c->metadata.method + ")");
  auto a = wtex::decode::decode_albedo(*c->diffuse);
  if (!a.ok()) throw Error(c.name() + ": " + a.error().message());
  return Image{a->width, a->height, 3, std::move(a->rgb)};
}

Image Object::residual_atlas(uint32_t view, double budget) const {
  const auto& c = impl_->container;
  check_budget(c.name(), budget);
  const wtex::runtime::ViewSetup s = captured_setup(c, view, 0, 0);
  auto r = wtex::runtime::decode_residual_atlas_cpu(c.view(), s.weights, budget);
  if (!r.ok()) throw Error(c.name() + ": " + r.error().message());
  return detail::from_layers(r.value(), c->atlas.width, c->atlas.height, 3);
}

Image Object::render_view(uint32_t view, uint32_t width, uint32_t height, double budget) const {
  const auto& c = impl_->container;
  check_budget(c.name(), budget);
  const wtex::runtime::ViewSetup s = captured_setup(c, view, width, height);
  auto r = wtex::runtime::render_cpu_reference(c.view(), s, wtex::runtime::RenderMode::Full, budget);
  if (!r.ok()) throw Error(c.name() + ": " + r.error().message());
  Image out{s.width, s.height, 4, std::vector<float>(size_t(s.width) * s.height * 4)};
  for (size_t i = 0; i < size_t(s.width) * s.height; ++i) {
    for (int k = 0; k < 3; ++k) out.pixels[i * 4 + k] = r->color.data[i * 3 + k];
    out.pixels[i * 4 + 3] = r->coverage.data[i];
  }
  return out;
}

}  // namespace wavetex
