// Writes a GltfDocument as .glb (binary container: JSON chunk + BIN chunk)
// or .gltf (JSON, the buffer embedded as a base64 data URI), chosen by the
// extension, atomically: a failure leaves no file behind.
#pragma once

#include <filesystem>

#include "common/core/result.h"
#include "export/gltf_document.h"

namespace wtex::exporter {

enum class GltfFormat { Binary, Text };
// ".glb" or ".gltf" (case-sensitive); InvalidArgument naming the path otherwise.
Result<GltfFormat> gltf_format_from_path(const std::filesystem::path& path);

Status write_gltf_file(GltfDocument document, const std::filesystem::path& path);

}  // namespace wtex::exporter
