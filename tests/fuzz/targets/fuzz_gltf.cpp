// Fuzz target: the validating glTF adapter (common/mesh/gltf_io.h) through
// tinygltf and its file-system callbacks. Each input is written as
// <root>/asset/model.gltf (or is read as GLB when it starts with "glTF")
// next to an external buffer and texture; a buffer outside the folder is
// marked (gltf_template.h), so a loaded mesh with a marker position means a
// URI escaped the folder. Tight caps keep every execution small. An accepted
// mesh must pass validate_mesh; every refusal names the file.
#include <cmath>
#include <cstddef>
#include <cstdint>

#include "common/mesh/gltf_io.h"
#include "fuzz_support.h"
#include "gltf_template.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const std::filesystem::path model = [] {
    const auto root = wtex_fuzz::scratch_dir("wtex_fuzz_gltf");
    wtex_fuzz::require(wtex_fuzz::write_gltf_asset_folder(root), "cannot write the asset folder");
    return root / "asset" / "model.gltf";
  }();
  wtex_fuzz::write_bytes(model, data, size);
  wtex::GltfLoadOptions options;
  options.max_file_bytes = 1 << 20;
  auto mesh = wtex::load_gltf(model, options);
  if (!mesh.ok()) {
    wtex_fuzz::require_names(mesh.error().message(), model.string());
    return 0;
  }
  wtex_fuzz::require(wtex::validate_mesh(*mesh, "fuzz").ok(), "load_gltf returned an invalid mesh");
  for (const auto& p : mesh->positions)
    for (int c = 0; c < 3; ++c)
      // Exact for nodes without a transform (as in the seeds); a transformed
      // escape is caught by the adapter's own tests (gltf_bad_input_test).
      wtex_fuzz::require(std::fabs(p[c]) != wtex_fuzz::kOutsideMarker, "a URI escaped the asset folder");
  return 0;
}
