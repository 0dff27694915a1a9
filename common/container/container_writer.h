// Writing a .wtex container: sections are collected in memory, laid out at
// aligned offsets, checksummed, and written through wtex::AtomicFileWriter
// (temp file + rename), so a crash never leaves a half-written file.
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <vector>

#include "common/container/atlas_section.h"
#include "common/container/coefficients_section.h"
#include "common/container/diffuse_section.h"
#include "common/container/eigen_texture_section.h"
#include "common/container/format.h"
#include "common/container/jpeg2000_section.h"
#include "common/container/mesh_section.h"
#include "common/container/metadata_section.h"
#include "common/container/specular_section.h"
#include "common/core/result.h"

namespace wtex::container {

struct RawSection {
  uint32_t type = 0;
  uint16_t payload_major = 1;
  uint16_t payload_minor = 0;
  uint32_t flags = 0;
  std::vector<uint8_t> payload;
};

class ContainerWriter {
 public:
  explicit ContainerWriter(uint32_t alignment = kDefaultAlignment) : alignment_(alignment) {}

  // Typed sections: serialized and validated (the error of a bad value is returned).
  Status add_metadata(const Metadata& metadata);
  Status add_mesh(const MeshData& mesh);
  Status add_atlas(const AtlasLayout& atlas);
  Status add_diffuse(const DiffuseParams& diffuse);
  Status add_specular(const SpecularParams& specular);
  Status add_coefficients(const CoefficientSet& coefficients);
  Status add_eigen_texture(const EigenTextureParams& eigen);  // baseline sections
  Status add_jpeg2000(const Jpeg2000Params& jpeg2000);
  // Any payload as it is, e.g. a section type of a later version. Not validated.
  void add_raw(RawSection section);

  // The whole file in memory (for tests and fuzz seeds).
  Result<std::vector<uint8_t>> build() const;
  // Atomically writes the file; on any error the target is left as it was.
  // It writes the sections as added: cross-section consistency is checked by
  // write_container(), which parses the finished bytes first.
  Status write(const std::filesystem::path& path) const;

 private:
  struct Plan {
    FileHeader header{};
    std::vector<SectionRecord> records;
  };
  Result<Plan> plan() const;
  uint32_t alignment_;
  std::vector<RawSection> sections_;
};

// Everything one container holds, for the common case of writing it at once.
struct ContainerContents {
  Metadata metadata;
  MeshData mesh;
  AtlasLayout atlas;
  std::optional<DiffuseParams> diffuse;
  std::optional<SpecularParams> specular;
  std::optional<CoefficientSet> coefficients;
  std::optional<EigenTextureParams> eigen_texture;  // --method eigen-texture
  std::optional<Jpeg2000Params> jpeg2000;           // --method jpeg2000
};

Result<ContainerWriter> make_writer(const ContainerContents& contents);
Status write_container(const std::filesystem::path& path, const ContainerContents& contents);

}  // namespace wtex::container
