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
#include "encoder/core/model_fit.h"
#include "encoder/core/reflection_model.h"
#include "encoder/core/session_sampling.h"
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

// Codes the parameter sections of one encode: metadata, mesh, atlas and
// (for the model-based methods) the albedo and lobe as stored.
class ParameterCoder {
 public:
  // `with_model`: write the albedo and lobe sections (false for image-based
  // coding and the baselines). `transform`, when given, is the block
  // transform whose (empty) coefficient table the fixed size includes.
  ParameterCoder(const SampledSession& session, const EncodeOptions& options, bool with_model,
                 const BlockTransform* transform);

  // The sections for this model. Compact storage codes the albedo with
  // albedo_codec.h at `albedo_step` (kDefaultAlbedoStep when 0);
  // decoded_albedo is then what decode_albedo() returns for the file.
  Result<ContainerParts> code(const FittedModel& model, float albedo_step) const;

 private:
  Status measure_fixed_bytes(ContainerParts& parts) const;

  const SampledSession& session_;
  const EncodeOptions& options_;
  bool with_model_;
  const BlockTransform* transform_;
};

Status attach_coefficients(const BlockTransform& transform, std::vector<container::CoefficientBlock> blocks,
                           ContainerParts& parts);

struct BuiltContainer {
  std::vector<uint8_t> file;
  uint64_t mesh_bytes = 0;  // the mesh section including its alignment padding
  // What the budget counts: the file without its mesh section.
  uint64_t container_bytes() const { return file.size() - mesh_bytes; }
};
Result<BuiltContainer> build_container_bytes(const ContainerParts& parts);

}  // namespace wtex::encoder
