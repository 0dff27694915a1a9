// wtex-export OBJECT.wtex -o OUT.glb|OUT.gltf: the fitted model as glTF 2.0
// (docs/export.md).
#include <cstdio>
#include <optional>
#include <string>

#include <CLI/CLI.hpp>

#include "common/cli/cli.h"
#include "common/container/container_reader.h"
#include "common/core/guarded_main.h"
#include "export/export_model.h"
#include "export/gltf_file.h"
#include "export/texture_files.h"

namespace {

constexpr const char* kTool = "wtex-export";

int fail(const std::string& message) { return wtex::cli::fail(kTool, message); }

struct Args {
  std::string input, output, textures;
  std::optional<uint32_t> view;
  double budget = 1.0;
  bool force = false;
  wtex::cli::Verbosity verbosity;
};

int export_object(const Args& a) {
  // The outputs' names and folders before the work.
  if (auto problem = wtex::cli::output_problem(a.output, false, a.force)) return fail(*problem);
  if (auto f = wtex::exporter::gltf_format_from_path(a.output); !f) return fail(f.error().message());
  if (!a.textures.empty())
    if (auto problem = wtex::cli::output_problem(a.textures, true, a.force)) return fail(*problem);
  auto c = wtex::container::read_container(a.input);
  if (!c) return fail(c.error().message());
  if (auto one = wtex::container::require_one_patch_side(c->view().atlas, a.input, "wtex-export"); !one)
    return fail(one.error().message());
  wtex::exporter::ExportOptions options;
  options.bake_view = a.view;
  options.budget = a.budget;
  auto model = wtex::exporter::build_export_model(c->view(), options, a.input);
  if (!model) return fail(model.error().message());
  if (!a.textures.empty()) {
    wtex::exporter::AtlasTextures t;
    auto albedo = wtex::exporter::albedo_image(c->view(), a.input);
    if (!albedo) return fail(albedo.error().message());
    t.albedo = std::move(albedo.value());
    if (a.view) {
      auto r = wtex::exporter::residual_image(c->view(), *a.view, a.budget, a.input);
      if (!r) return fail(r.error().message());
      t.residual = std::move(r.value());
      t.view = a.view;
    }
    if (auto st = wtex::exporter::write_atlas_textures(t, a.textures); !st) return fail(st.error().message());
  }
  auto doc = wtex::exporter::make_gltf_document(model.value(), "wavetex wtex-export", a.input);
  if (!doc) return fail(doc.error().message());
  if (auto st = wtex::exporter::write_gltf_file(std::move(doc.value()), a.output); !st) return fail(st.error().message());
  if (a.verbosity.quiet) return 0;
  const auto& s = model->specular;
  std::printf("wrote %s: %zu faces, %dx%d base colour%s, roughness %.3f, specular colour (%.3f, %.3f, %.3f)%s\n",
              a.output.c_str(), model->mesh.indices.size() / 3, model->base_color.width, model->base_color.height,
              a.view ? (" (view " + std::to_string(*a.view) + " residual baked)").c_str() : "", s.roughness,
              s.specular_color[0], s.specular_color[1], s.specular_color[2],
              s.clamped ? " (F0 clamped to 1)" : (s.present ? "" : " (no lobe)"));
  return 0;
}

}  // namespace

static int run_tool(int argc, char** argv) {
  CLI::App app{"wtex-export: write a .wtex container's fitted model as glTF 2.0: the mesh with the atlas texture "
               "coordinates, the albedo as base colour, the specular lobe as roughness + KHR_materials_specular "
               "(docs/export.md).",
               kTool};
  Args a;
  wtex::cli::add_version(app, kTool);
  app.add_option("container", a.input, ".wtex file")->required();
  wtex::cli::add_output(app, a.output, "OUT.glb (binary) or OUT.gltf (text, buffers embedded)")->required();
  app.add_option("--view", a.view, "bake captured view N's residual into the base colour (an as-captured look)");
  app.add_option("--textures", a.textures,
                 "also write the atlases to this folder: albedo.png/.exr and, with --view, residual_viewN.exr and "
                 "base_color_viewN.png");
  app.add_option("--budget", a.budget, "share of each block's coefficients the --view decode keeps, (0, 1]")
      ->check(CLI::Range(1e-9, 1.0))
      ->capture_default_str();
  wtex::cli::add_force(app, a.force, "replace OUT and the --textures folder if they exist");
  wtex::cli::add_verbosity(app, a.verbosity, "print nothing on stdout (the files and the exit status only)",
                           "also print the version on stderr");
  if (auto rc = wtex::cli::parse(app, kTool, argc, argv)) return *rc;
  wtex::cli::announce(a.verbosity, kTool);
  return export_object(a);
}

// An escaped exception (out of host memory) is an error line, not an abort.
int main(int argc, char** argv) { return wtex::guarded_main("wtex-export", [&] { return run_tool(argc, argv); }); }
