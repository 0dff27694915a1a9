#include "export/gltf_file.h"

#include <cstdint>
#include <cstring>
#include <limits>

#include "common/core/atomic_file.h"
#include "common/core/base64.h"

namespace wtex::exporter {

namespace {

constexpr uint32_t kGlbMagic = 0x46546C67;  // "glTF"
constexpr uint32_t kGlbVersion = 2;
constexpr uint32_t kChunkJson = 0x4E4F534A;  // "JSON"
constexpr uint32_t kChunkBin = 0x004E4942;   // "BIN\0"

void put_u32(std::string& out, uint32_t v) {
  char b[4];
  std::memcpy(b, &v, 4);  // little-endian host (checked in gltf_document.cpp)
  out.append(b, 4);
}

// GLB 2.0: 12-byte header, then chunks of (length, type, data) with data
// padded to 4 bytes, JSON with spaces and BIN with zeros.
Result<std::string> glb_bytes(const GltfDocument& d, const std::string& what) {
  std::string json = d.json.dump();
  while (json.size() % 4 != 0) json.push_back(' ');
  const uint64_t total = 12 + 8 + json.size() + 8 + d.buffer.size();
  if (total > std::numeric_limits<uint32_t>::max())
    return make_error(ErrorCode::LimitExceeded, what + ": " + std::to_string(total) + " bytes is over GLB's 4 GiB");
  std::string out;
  out.reserve(total);
  put_u32(out, kGlbMagic);
  put_u32(out, kGlbVersion);
  put_u32(out, static_cast<uint32_t>(total));
  put_u32(out, static_cast<uint32_t>(json.size()));
  put_u32(out, kChunkJson);
  out += json;
  put_u32(out, static_cast<uint32_t>(d.buffer.size()));  // already 4-byte aligned
  put_u32(out, kChunkBin);
  out += d.buffer;
  return out;
}

}  // namespace

Result<GltfFormat> gltf_format_from_path(const std::filesystem::path& path) {
  const std::string ext = path.extension().string();
  if (ext == ".glb") return GltfFormat::Binary;
  if (ext == ".gltf") return GltfFormat::Text;
  return make_error(ErrorCode::InvalidArgument, path.string() + ": the output must end in .glb or .gltf");
}

Status write_gltf_file(GltfDocument document, const std::filesystem::path& path) {
  auto format = gltf_format_from_path(path);
  if (!format) return format.error();
  if (format.value() == GltfFormat::Text) {
    document.json["buffers"][0]["uri"] = "data:application/octet-stream;base64," + base64_encode(document.buffer);
    return write_file_atomic(path, document.json.dump() + "\n");
  }
  auto bytes = glb_bytes(document, path.string());
  if (!bytes) return bytes.error();
  return write_file_atomic(path, bytes.value());
}

}  // namespace wtex::exporter
