// What wtex-export writes, independent of the file format: a mesh with one
// vertex per face corner (each face has its own atlas patch, so corners
// shared in the container's mesh get different texture coordinates), the
// base-colour atlas and the PBR parameters of the specular fit
// (docs/export.md).
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "common/container/container_reader.h"
#include "common/core/result.h"
#include "common/image/image.h"
#include "export/pbr_mapping.h"

namespace wtex::exporter {

struct ExportMesh {
  std::vector<glm::vec3> positions;  // 3 per face
  std::vector<glm::vec3> normals;    // unit, one per position
  std::vector<glm::vec2> uvs;        // atlas coordinates in [0, 1], v down (glTF)
  std::vector<uint32_t> indices;     // 0, 1, 2, 3, ...
};

struct ExportModel {
  ExportMesh mesh;
  ImageF base_color;  // linear RGB, the atlas size
  PbrSpecular specular;
};

struct ExportOptions {
  std::optional<uint32_t> bake_view;  // --view N: that captured view's residual baked into the base colour
  double budget = 1.0;                // share of each block's coefficients the bake decodes
};

// The container's faces as corners with atlas UVs; errors name `what`.
Result<ExportMesh> atlas_mesh(const container::ContainerView& c, const std::string& what);

// The decoded albedo K_d as an RGB image. NotFound without a diffuse section.
Result<ImageF> albedo_image(const container::ContainerView& c, const std::string& what);
// Captured view `view`'s residual atlas, RGB, signed (zero without a residual).
Result<ImageF> residual_image(const container::ContainerView& c, uint32_t view, double budget, const std::string& what);
// K_d + residual, clamped to [0, 1]: the base colour of --view N.
ImageF baked_base_color(const ImageF& albedo, const ImageF& residual);

Result<ExportModel> build_export_model(const container::ContainerView& c, const ExportOptions& options,
                                       const std::string& what);

}  // namespace wtex::exporter
