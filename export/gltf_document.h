// An ExportModel as a glTF 2.0 document: the JSON and the one binary buffer
// it refers to (mesh attributes, indices, the base-colour PNG). Writing it
// as .gltf or .glb is gltf_file.h's job.
#pragma once

#include <string>

#include <nlohmann/json.hpp>

#include "common/core/result.h"
#include "export/export_model.h"

namespace wtex::exporter {

struct GltfDocument {
  nlohmann::json json;  // buffers[0] has byteLength only; the file writer adds its uri or not
  std::string buffer;   // little-endian, 4-byte aligned views
};

// `generator` goes to asset.generator. Errors (the PNG encoding) name `what`.
Result<GltfDocument> make_gltf_document(const ExportModel& model, const std::string& generator,
                                        const std::string& what);

}  // namespace wtex::exporter
