// The one validating glTF 2.0 adapter (through tinygltf). Nothing else in the
// project outside common/mesh includes <tiny_gltf.h>.
#pragma once

#include <cstdint>
#include <filesystem>

#include "common/core/result.h"
#include "common/mesh/mesh.h"

namespace wtex {

// Caps on the merged mesh (all primitives of all nodes), the same as the
// container's (common/container/limits.h), checked before each primitive is
// appended.
inline constexpr uint64_t kMaxGltfVertices = 1u << 24;
inline constexpr uint64_t kMaxGltfTriangles = 1u << 24;

struct GltfLoadOptions {
  // Cap on the .gltf/.glb file and on each external buffer/image it names.
  uint64_t max_file_bytes = 256ull << 20;
  // Decode the base-colour texture with our PNG reader as sRGB (glTF
  // base-colour textures are sRGB by definition). Only PNG is decoded: a
  // JPEG base-colour texture is an Unsupported error unless this is false.
  bool load_base_color = true;
};

// Loads every mesh primitive reachable from the default scene (or from all
// root nodes when no scene is declared), applies node matrices / TRS down the
// hierarchy, and merges the primitives into one Mesh. Only mode TRIANGLES is
// accepted. Normals are computed area-weighted where a primitive has none
// (and renormalised where given). External URIs must stay inside the asset's
// folder (absolute URIs are looked up inside it too). Primitives must agree
// on having TEXCOORD_0 and on the base-colour texture (one merged mesh holds
// one texture). Errors (all naming the file): NotFound (the file or a
// referenced file), Io, InvalidData (bad JSON, NaN/Inf, empty, escaping URI,
// node cycle), OutOfBounds (indices, accessors, bufferViews), Unsupported
// (extensionsRequired, non-triangle mode, sparse accessors), LimitExceeded.
Result<Mesh> load_gltf(const std::filesystem::path& path, const GltfLoadOptions& options = {});

// Writes a self-contained .gltf (buffer and texture embedded as base64 data
// URIs; the texture as 8-bit sRGB PNG), one node with identity transform,
// atomically. The mesh must pass validate_mesh.
Status write_gltf(const Mesh& mesh, const std::filesystem::path& path);

}  // namespace wtex
