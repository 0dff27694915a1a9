#include "common/container/atlas_section.h"

#include "common/container/byte_io.h"
#include "common/container/format.h"
#include "common/container/limits.h"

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

Status validate(const AtlasLayout& a, const std::string& where, ErrorCode code) {
  WTEX_TRY(check_dimensions(a.patch_size, a.width, a.height, a.origins.size(), where, code));
  if (a.face_flags.size() != a.origins.size()) return bad(code, where, "face flags and origins differ in count");
  for (size_t f = 0; f < a.origins.size(); ++f) {
    // 64-bit sums: x + m cannot wrap.
    uint64_t x_end = uint64_t{a.origins[f].x} + a.patch_size;
    uint64_t y_end = uint64_t{a.origins[f].y} + a.patch_size;
    if (x_end > a.width || y_end > a.height)
      return bad(ErrorCode::OutOfBounds, where,
                 "patch of face " + std::to_string(f) + " at (" + std::to_string(a.origins[f].x) + ", " +
                     std::to_string(a.origins[f].y) + ") size " + std::to_string(a.patch_size) +
                     " lies outside the " + std::to_string(a.width) + "x" + std::to_string(a.height) + " atlas");
    if ((a.face_flags[f] & ~kKnownFaceFlags) != 0)
      return bad(ErrorCode::Unsupported, where, "face " + std::to_string(f) + " has unknown flags " +
                                                    std::to_string(a.face_flags[f]));
  }
  return ok_status();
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
  PayloadBuilder b(sizeof(AtlasHeader));
  h.origins_offset = b.append_array(a.origins);
  h.face_flags_offset = b.append_array(a.face_flags);
  b.set_header(h);
  return b.take();
}

Result<AtlasLayout> parse_atlas(std::span<const uint8_t> payload, const std::string& where) {
  auto hr = load_payload_header<AtlasHeader>(payload, where);
  if (!hr) return hr.error();
  const AtlasHeader& h = *hr;
  WTEX_TRY(check_dimensions(h.patch_size, h.width, h.height, h.face_count, where, ErrorCode::InvalidData));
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
  WTEX_TRY(validate(a, where, ErrorCode::InvalidData));
  return a;
}

}  // namespace wtex::container
