// Turning the encoder's results into .wtex sections (docs/container.md):
// the reflection parameters are coded first, because the residual is
// computed against what the decoder will see, not against the exact fit.
#pragma once

#include <cstdint>
#include <vector>

#include <glm/vec3.hpp>

#include "common/container/container_writer.h"
#include "common/mesh/mesh.h"
#include "common/session/session.h"
#include "encoder/core/block_transform.h"
#include "encoder/core/capture_grid.h"
#include "encoder/core/encode_options.h"
#include "encoder/core/reflection_model.h"
#include "encoder/core/texel_geometry.h"

namespace wtex::encoder {

struct ContainerParts {
  container::ContainerContents contents;
  std::vector<glm::vec3> decoded_albedo;  // faces·m·m, as a decoder reconstructs it
  SpecularLobe decoded_lobe;
  // Bytes of everything except the mesh section and the coefficient entries
  // (header, table, metadata, atlas, parameters, coefficient block table).
  uint64_t fixed_bytes_without_entries = 0;
  // Paper storage: QuantizedInt32; compact storage: Compact (set by
  // assemble_fixed_parts, used by attach_coefficients).
  container::EntryEncoding entry_encoding = container::EntryEncoding::QuantizedInt32;
  uint64_t albedo_bytes = 0;  // the albedo blob (compact) or byte array (paper)
};

// Codes the albedo and lobe per options.storage, fills metadata, mesh and
// atlas, and (when `transform` is given) measures the fixed size with an
// empty coefficient block per (face, channel). Compact storage codes the
// albedo with albedo_codec.h at options.albedo_step (kDefaultAlbedoStep when
// 0); decoded_albedo is then what decode_albedo() returns for the file.
Status assemble_fixed_parts(const Session& session, const CaptureGrid& grid, const Mesh& mesh, const TexelGeometry& geometry,
                            const EncodeOptions& options, const std::vector<bool>& face_unobserved,
                            const std::vector<glm::vec3>& albedo, const SpecularLobe& lobe,
                            const BlockTransform* transform, ContainerParts& parts);

Status attach_coefficients(const BlockTransform& transform, std::vector<container::CoefficientBlock> blocks,
                           ContainerParts& parts);

struct BuiltContainer {
  std::vector<uint8_t> file;
  uint64_t mesh_bytes = 0;  // the mesh section including its alignment padding
};
Result<BuiltContainer> build_container_bytes(const ContainerParts& parts);

}  // namespace wtex::encoder
