// Reading a .wtex container: structure (container_layout.h), then every known
// section's payload, then the checks that tie sections together. Nothing is
// trusted before it is checked; every error names the file and the section.
#pragma once

#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <span>
#include <string>

#include "common/container/atlas_section.h"
#include "common/container/coefficients_section.h"
#include "common/container/container_layout.h"
#include "common/container/diffuse_section.h"
#include "common/container/eigen_texture_section.h"
#include "common/container/jpeg2000_section.h"
#include "common/container/mesh_section.h"
#include "common/container/metadata_section.h"
#include "common/container/specular_section.h"
#include "common/core/result.h"

namespace wtex::container {

struct ParseOptions {
  ChecksumPolicy checksums = ChecksumPolicy::Verify;
};

// Metadata, mesh and atlas are required (NotFound without them); the others
// depend on the method. The coefficients view and layout spans point into
// the parsed bytes.
struct ContainerView {
  ContainerLayout layout;
  Metadata metadata;
  MeshData mesh;
  AtlasLayout atlas;
  std::optional<DiffuseParams> diffuse;
  std::optional<SpecularParams> specular;
  std::optional<CoefficientsView> coefficients;
  std::optional<EigenTextureParams> eigen_texture;  // baselines (common/baselines decodes them)
  std::optional<Jpeg2000Params> jpeg2000;
};

// The entry point for memory buffers and fuzzers. `name` starts every message.
Result<ContainerView> parse_container(std::span<const uint8_t> bytes, const std::string& name,
                                      const ParseOptions& options = {});

// A container read from disk: owns its bytes (one read into a buffer aligned
// to kDefaultAlignment, so aligned sections stay aligned in memory) and the
// view into them. Movable; the view stays valid across moves.
class Container {
 public:
  const ContainerView& view() const { return view_; }
  const ContainerView* operator->() const { return &view_; }
  std::span<const uint8_t> bytes() const { return {data_.get(), size_}; }
  const std::string& name() const { return name_; }

 private:
  struct AlignedFree {
    void operator()(uint8_t* p) const;
  };
  friend Result<Container> read_container(const std::filesystem::path&, const ParseOptions&);
  std::unique_ptr<uint8_t[], AlignedFree> data_;
  size_t size_ = 0;
  std::string name_;
  ContainerView view_;
};

// Reads the whole file (refusing files above limits::kMaxFileBytes) and parses it.
Result<Container> read_container(const std::filesystem::path& path, const ParseOptions& options = {});

// Reads a whole file into memory with the same caps (for inspection tools).
Result<std::vector<uint8_t>> read_container_bytes(const std::filesystem::path& path);

}  // namespace wtex::container
