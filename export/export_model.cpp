// The pieces of an export put together: mesh, base colour (with the
// residual of --view baked in), PBR specular.
#include "export/export_model.h"

namespace wtex::exporter {

Result<ExportModel> build_export_model(const container::ContainerView& c, const ExportOptions& options,
                                       const std::string& what) {
  ExportModel model;
  auto mesh = atlas_mesh(c, what);
  if (!mesh) return mesh.error();
  model.mesh = std::move(mesh.value());
  auto albedo = albedo_image(c, what);
  if (!albedo) return albedo.error();
  model.base_color = std::move(albedo.value());
  if (options.bake_view) {
    auto residual = residual_image(c, *options.bake_view, options.budget, what);
    if (!residual) return residual.error();
    model.base_color = baked_base_color(model.base_color, residual.value());
  }
  model.specular = map_specular(c.specular ? decode::decode_lobe(*c.specular) : decode::Lobe{});
  return model;
}

}  // namespace wtex::exporter
