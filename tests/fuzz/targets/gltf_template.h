// The asset folder the glTF fuzz target loads its inputs from: an external
// buffer (a tetrahedron) and a 2x2 PNG texture inside the folder, and a
// second buffer *outside* it whose positions are all kOutsideMarker. A mesh
// that loads with a marker position proves that a URI escaped the folder.
#pragma once

#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "common/image/png_io.h"

namespace wtex_fuzz {

inline constexpr float kOutsideMarker = 12345.0f;

// 4 float3 positions (48 bytes) then 12 uint16 indices (24 bytes).
inline std::string tetrahedron_buffer(bool marker) {
  const float inside[12] = {0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1};
  float pos[12];
  for (int i = 0; i < 12; ++i) pos[i] = marker ? kOutsideMarker + static_cast<float>(i % 3) : inside[i];
  const uint16_t idx[12] = {0, 2, 1, 0, 1, 3, 0, 3, 2, 1, 2, 3};
  std::string out(sizeof(pos) + sizeof(idx), '\0');
  std::memcpy(out.data(), pos, sizeof(pos));
  std::memcpy(out.data() + sizeof(pos), idx, sizeof(idx));
  return out;
}

// <root>/asset/{buffer.bin, texture.png} and <root>/outside.bin.
inline bool write_gltf_asset_folder(const std::filesystem::path& root) {
  std::error_code ec;
  std::filesystem::create_directories(root / "asset", ec);
  if (ec) return false;
  std::ofstream(root / "asset" / "buffer.bin", std::ios::binary) << tetrahedron_buffer(false);
  std::ofstream(root / "outside.bin", std::ios::binary) << tetrahedron_buffer(true);
  wtex::ImageF tex(2, 2, 3, 0.5f);
  tex.at(1, 1, 0) = 1.0f;
  return wtex::write_png(tex, root / "asset" / "texture.png", 8, wtex::TransferFunction::Srgb).ok();
}

// A glTF that uses the external buffer (or, with `escape`, the one outside
// the folder) and, with `texture`, the PNG as base colour.
inline std::string tetrahedron_gltf(const std::string& buffer_uri, bool texture) {
  std::string s = R"({"asset":{"version":"2.0"},"scene":0,"scenes":[{"nodes":[0]}],)"
                  R"("nodes":[{"mesh":0}],)"
                  R"("meshes":[{"primitives":[{"attributes":{"POSITION":0)";
  s += texture ? R"(,"TEXCOORD_0":2},"indices":1,"material":0}]}],)" : R"(},"indices":1}]}],)";
  s += R"("buffers":[{"uri":")" + buffer_uri + R"(","byteLength":72}],)"
       R"("bufferViews":[{"buffer":0,"byteOffset":0,"byteLength":48},{"buffer":0,"byteOffset":48,"byteLength":24})";
  s += texture ? R"(,{"buffer":0,"byteOffset":0,"byteLength":32}],)" : "],";
  s += R"("accessors":[{"bufferView":0,"componentType":5126,"count":4,"type":"VEC3","min":[0,0,0],"max":[1,1,1]},)"
       R"({"bufferView":1,"componentType":5123,"count":12,"type":"SCALAR"})";
  if (texture) {
    s += R"(,{"bufferView":2,"componentType":5126,"count":4,"type":"VEC2"}],)"
         R"("materials":[{"pbrMetallicRoughness":{"baseColorTexture":{"index":0}}}],)"
         R"("textures":[{"source":0}],"images":[{"uri":"texture.png"}]})";
  } else {
    s += "]}";
  }
  return s;
}

}  // namespace wtex_fuzz
