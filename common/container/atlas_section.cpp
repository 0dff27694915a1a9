#include "common/container/atlas_section.h"

#include <algorithm>
#include <bit>
#include <cstring>

#include "common/container/byte_io.h"
#include "common/container/format.h"
#include "common/container/limits.h"
#include "common/container/varint.h"
#include "common/container/zstd_frame.h"

namespace wtex::container {

namespace {

static_assert(sizeof(PatchOrigin) == 8, "PatchOrigin is copied as two uint32");

Error bad(ErrorCode code, const std::string& where, const std::string& what) {
  return make_error(code, where + ": " + what);
}

Status check_dimensions(uint32_t m, uint32_t w, uint32_t h, uint64_t faces, const std::string& where,
                        ErrorCode code) {
  if (m == 0 || w == 0 || h == 0) return bad(code, where, "patch size and atlas size must be positive");
  if (m > limits::kMaxPatchSize)
    return bad(ErrorCode::LimitExceeded, where, "patch size " + std::to_string(m) + " is above the limit of " +
                                                    std::to_string(limits::kMaxPatchSize));
  if (w > limits::kMaxAtlasSide || h > limits::kMaxAtlasSide)
    return bad(ErrorCode::LimitExceeded, where, "atlas " + std::to_string(w) + "x" + std::to_string(h) +
                                                    " is above the limit of " + std::to_string(limits::kMaxAtlasSide) +
                                                    " per side");
  if (faces == 0) return bad(code, where, "atlas has no faces");
  if (faces > limits::kMaxFaces)
    return bad(ErrorCode::LimitExceeded, where, std::to_string(faces) + " faces, above the limit of " +
                                                    std::to_string(limits::kMaxFaces));
  return ok_status();
}

// Mixed sides: one class per face, each side 2^class in 2..patch_size, the
// largest equal to patch_size, and at least two distinct sides (a uniform
// atlas is written as major 1, so each layout has one encoding).
Status validate_size_classes(const AtlasLayout& a, const std::string& where, ErrorCode code) {
  if (a.size_classes.empty()) return ok_status();
  if (a.size_classes.size() != a.origins.size()) return bad(code, where, "size classes and origins differ in count");
  uint8_t lo = a.size_classes[0], hi = a.size_classes[0];
  for (size_t f = 0; f < a.size_classes.size(); ++f) {
    const uint8_t c = a.size_classes[f];
    // c <= 10 keeps the shift below 2^10 = kMaxPatchSize.
    if (c < 1 || c > 10 || (1u << c) > a.patch_size)
      return bad(code, where, "face " + std::to_string(f) + " has size class " + std::to_string(c) +
                                  ", not a patch side 2^c in 2.." + std::to_string(a.patch_size));
    lo = std::min(lo, c);
    hi = std::max(hi, c);
  }
  if ((1u << hi) != a.patch_size)
    return bad(code, where, "the largest patch side is " + std::to_string(1u << hi) + " but the atlas patch size is " +
                                std::to_string(a.patch_size));
  if (lo == hi) return bad(code, where, "every face has the same size class: a uniform atlas has no size classes");
  return ok_status();
}

Status validate(const AtlasLayout& a, const std::string& where, ErrorCode code) {
  WTEX_TRY(check_dimensions(a.patch_size, a.width, a.height, a.origins.size(), where, code));
  if (a.face_flags.size() != a.origins.size()) return bad(code, where, "face flags and origins differ in count");
  WTEX_TRY(validate_size_classes(a, where, code));
  for (size_t f = 0; f < a.origins.size(); ++f) {
    // 64-bit sums: x + m cannot wrap.
    const uint32_t m = a.side(f);
    uint64_t x_end = uint64_t{a.origins[f].x} + m;
    uint64_t y_end = uint64_t{a.origins[f].y} + m;
    if (x_end > a.width || y_end > a.height)
      return bad(ErrorCode::OutOfBounds, where,
                 "patch of face " + std::to_string(f) + " at (" + std::to_string(a.origins[f].x) + ", " +
                     std::to_string(a.origins[f].y) + ") size " + std::to_string(m) +
                     " lies outside the " + std::to_string(a.width) + "x" + std::to_string(a.height) + " atlas");
    if ((a.face_flags[f] & ~kKnownFaceFlags) != 0)
      return bad(ErrorCode::Unsupported, where, "face " + std::to_string(f) + " has unknown flags " +
                                                    std::to_string(a.face_flags[f]));
  }
  return ok_status();
}


// The coded arrays: origins as zigzag deltas (row-major and Morton packings
// repeat a few deltas, which zstd then codes in a few bits), flags as
// varints, then the size classes as bytes.
std::vector<uint8_t> coded_stream(const AtlasLayout& a) {
  std::vector<uint8_t> s;
  s.reserve(a.origins.size() * 3);
  int64_t px = 0, py = 0;
  for (const PatchOrigin& o : a.origins) {
    put_varint(s, zigzag(int64_t{o.x} - px));
    put_varint(s, zigzag(int64_t{o.y} - py));
    px = o.x;
    py = o.y;
  }
  for (uint32_t f : a.face_flags) put_varint(s, f);
  s.insert(s.end(), a.size_classes.begin(), a.size_classes.end());
  return s;
}

// The most bytes a face's varints take: two 64-bit deltas (10 bytes each), a
// 32-bit flag word (5) and a size class (1).
constexpr uint64_t kMaxCodedBytesPerFace = 26;

Status read_coded_stream(std::span<const uint8_t> raw, AtlasLayout& a, bool has_classes, const std::string& where) {
  VarintReader r(raw);
  int64_t x = 0, y = 0;
  for (PatchOrigin& o : a.origins) {
    uint64_t dx = 0, dy = 0;
    if (!r.read(dx) || !r.read(dy)) return bad(ErrorCode::InvalidData, where, "coded atlas: origins are cut short");
    x += unzigzag(dx);
    y += unzigzag(dy);
    // Origins are u32: anything else cannot be a patch inside the atlas.
    if (x < 0 || y < 0 || x > UINT32_MAX || y > UINT32_MAX)
      return bad(ErrorCode::OutOfBounds, where, "coded atlas: an origin leaves the u32 range");
    o = {static_cast<uint32_t>(x), static_cast<uint32_t>(y)};
  }
  for (uint32_t& f : a.face_flags) {
    uint64_t v = 0;
    if (!r.read(v) || v > UINT32_MAX) return bad(ErrorCode::InvalidData, where, "coded atlas: bad face flags");
    f = static_cast<uint32_t>(v);
  }
  if (has_classes) {
    a.size_classes.resize(a.origins.size());
    if (!r.read_bytes(a.size_classes.data(), a.size_classes.size()))
      return bad(ErrorCode::InvalidData, where, "coded atlas: size classes are cut short");
  }
  if (r.remaining() != 0) return bad(ErrorCode::InvalidData, where, "coded atlas: bytes after the arrays");
  return ok_status();
}

Result<std::vector<uint8_t>> serialize_coded(const AtlasLayout& a, AtlasHeader h) {
  const std::vector<uint8_t> raw = coded_stream(a);
  auto frame = zstd_compress(raw, 9);  // level 19 is 1-2 s per build at a million faces
  if (!frame.ok()) return frame.error();
  h.reserved0 = a.mixed_sizes() ? kAtlasCodedHasSizeClasses : 0u;
  PayloadBuilder b(sizeof(AtlasHeader));
  h.origins_offset = b.append_array(frame.value());
  h.face_flags_offset = frame->size();
  h.size_classes_offset = raw.size();
  b.set_header(h);
  return b.take();
}

Result<AtlasLayout> parse_coded(std::span<const uint8_t> payload, const AtlasHeader& h, const std::string& where) {
  if ((h.reserved0 & ~kAtlasCodedHasSizeClasses) != 0)
    return bad(ErrorCode::Unsupported, where, "coded atlas: unknown stream flags " + std::to_string(h.reserved0));
  const uint64_t frame_bytes = h.face_flags_offset, raw_bytes = h.size_classes_offset;
  WTEX_TRY(check_array(payload, h.header_bytes, h.origins_offset, frame_bytes, 1, where, "coded atlas frame"));
  // At least 3 bytes per face (two deltas and a flag), at most 26: checked
  // before anything is allocated.
  if (raw_bytes < uint64_t{h.face_count} * 3 || raw_bytes > uint64_t{h.face_count} * kMaxCodedBytesPerFace)
    return bad(ErrorCode::InvalidData, where, "coded atlas: " + std::to_string(raw_bytes) + " bytes cannot hold " +
                                                  std::to_string(h.face_count) + " faces");
  auto raw = zstd_decompress(payload.subspan(h.origins_offset, frame_bytes), raw_bytes, where + ": coded atlas");
  if (!raw.ok()) return raw.error();
  AtlasLayout a;
  a.patch_size = h.patch_size;
  a.width = h.width;
  a.height = h.height;
  a.coded = true;
  a.origins.resize(h.face_count);
  a.face_flags.resize(h.face_count);
  WTEX_TRY(read_coded_stream(raw.value(), a, (h.reserved0 & kAtlasCodedHasSizeClasses) != 0, where));
  WTEX_TRY(validate(a, where, ErrorCode::InvalidData));
  return a;
}

}  // namespace

Result<std::vector<uint8_t>> serialize_atlas(const AtlasLayout& a) {
  WTEX_TRY(validate(a, "atlas", ErrorCode::InvalidArgument));
  AtlasHeader h{};
  h.header_bytes = sizeof(AtlasHeader);
  h.face_count = a.face_count();
  h.patch_size = a.patch_size;
  h.width = a.width;
  h.height = a.height;
  if (a.coded) return serialize_coded(a, h);
  PayloadBuilder b(sizeof(AtlasHeader));
  h.origins_offset = b.append_array(a.origins);
  h.face_flags_offset = b.append_array(a.face_flags);
  if (a.mixed_sizes()) h.size_classes_offset = b.append_array(a.size_classes);
  b.set_header(h);
  return b.take();
}

uint16_t atlas_payload_major(const AtlasLayout& a) {
  if (a.coded) return kAtlasCodedPayloadMajor;
  return a.mixed_sizes() ? kAtlasMixedPayloadMajor : kAtlasPayloadMajor;
}

Result<AtlasLayout> atlas_with_sides(AtlasLayout a, const std::vector<uint32_t>& sides) {
  if (sides.size() != a.origins.size())
    return make_error(ErrorCode::InvalidArgument, "atlas: " + std::to_string(sides.size()) + " patch sides for " +
                                                      std::to_string(a.origins.size()) + " faces");
  a.size_classes.clear();
  uint32_t largest = 0;
  for (uint32_t s : sides) {
    if (s < 2 || s > limits::kMaxPatchSize || !std::has_single_bit(s))
      return make_error(ErrorCode::InvalidArgument,
                        "atlas: patch side " + std::to_string(s) + " is not a power of two in 2.." +
                            std::to_string(limits::kMaxPatchSize));
    largest = std::max(largest, s);
  }
  a.patch_size = largest;
  const bool uniform = std::all_of(sides.begin(), sides.end(), [&](uint32_t s) { return s == largest; });
  if (!uniform)
    for (uint32_t s : sides) a.size_classes.push_back(static_cast<uint8_t>(std::countr_zero(s)));
  WTEX_TRY(validate(a, "atlas", ErrorCode::InvalidArgument));
  return a;
}

Status require_one_patch_side(const AtlasLayout& a, const std::string& name, const std::string& tool) {
  if (!a.mixed_sizes()) return ok_status();
  return make_error(ErrorCode::Unsupported, name + ": its faces have patches of different sides (up to " +
                                                std::to_string(a.patch_size) + "); " + tool +
                                                " handles atlases of one patch side only");
}

Result<AtlasLayout> parse_atlas(std::span<const uint8_t> payload, const std::string& where, uint16_t payload_major) {
  auto hr = load_payload_header<AtlasHeader>(payload, where);
  if (!hr) return hr.error();
  const AtlasHeader& h = *hr;
  WTEX_TRY(check_dimensions(h.patch_size, h.width, h.height, h.face_count, where, ErrorCode::InvalidData));
  if (payload_major == kAtlasCodedPayloadMajor) return parse_coded(payload, h, where);
  WTEX_TRY(check_array(payload, h.header_bytes, h.origins_offset, h.face_count, 8, where, "patch origins"));
  WTEX_TRY(check_array(payload, h.header_bytes, h.face_flags_offset, h.face_count, 4, where, "face flags"));
  AtlasLayout a;
  a.patch_size = h.patch_size;
  a.width = h.width;
  a.height = h.height;
  a.origins.resize(h.face_count);
  a.face_flags.resize(h.face_count);
  std::memcpy(a.origins.data(), payload.data() + h.origins_offset, uint64_t{h.face_count} * 8);
  std::memcpy(a.face_flags.data(), payload.data() + h.face_flags_offset, uint64_t{h.face_count} * 4);
  if (payload_major == kAtlasMixedPayloadMajor) {
    WTEX_TRY(check_array(payload, h.header_bytes, h.size_classes_offset, h.face_count, 1, where, "size classes"));
    a.size_classes.resize(h.face_count);
    std::memcpy(a.size_classes.data(), payload.data() + h.size_classes_offset, h.face_count);
  }
  WTEX_TRY(validate(a, where, ErrorCode::InvalidData));
  return a;
}

}  // namespace wtex::container
