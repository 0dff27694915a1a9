// OpenEXR file layout (openexr.com, "OpenEXR File Layout"): magic 76 2f 31 01,
// a 4-byte version field with flags, then one header (several for multi-part
// files, ended by an empty header) of attributes: name\0 type\0 int32 size,
// then size bytes of value; a header ends with a 0 byte.
#include "common/image/exr_header_check.h"

#include <cstdint>
#include <cstring>
#include <utility>

#include "common/image/image.h"

namespace wtex {

namespace {

constexpr uint32_t kMultiPartFlag = 0x1000;
constexpr int kMaxParts = 1024;

struct Cursor {
  std::string_view s;
  size_t pos = 0;
  bool has(size_t n) const { return n <= s.size() - pos; }
};

int32_t read_i32(const char* p) {
  uint32_t u = 0;
  for (int i = 4; i-- > 0;) u = (u << 8) | static_cast<unsigned char>(p[i]);
  int32_t v;
  std::memcpy(&v, &u, 4);
  return v;
}

// OpenEXR reads the value of a known attribute type by the type alone and
// does not skip to the declared size, so a size that differs from what the
// type implies would make its parse and ours part ways. Fixed-size types:
int fixed_size(std::string_view type) {
  static const std::pair<const char*, int> kSizes[] = {
      {"box2i", 16},  {"box2f", 16},    {"chromaticities", 32}, {"compression", 1}, {"double", 8},
      {"envmap", 1},  {"float", 4},     {"int", 4},             {"keycode", 28},    {"lineOrder", 1},
      {"m33f", 36},   {"m33d", 72},     {"m44f", 64},           {"m44d", 128},      {"rational", 8},
      {"tiledesc", 9}, {"timecode", 8}, {"v2i", 8},             {"v2f", 8},         {"v2d", 16},
      {"v3i", 12},    {"v3f", 12},      {"v3d", 24},            {"deepImageState", 1}};
  for (const auto& [name, size] : kSizes)
    if (type == name) return size;
  return -1;
}

// The bytes OpenEXR consumes for a channel list: entries of name\0 + 16
// bytes, ended by an empty name. -1 when the list does not end in `value`.
long long channel_list_size(std::string_view value) {
  size_t pos = 0;
  while (pos < value.size()) {
    if (value[pos] == '\0') return static_cast<long long>(pos + 1);
    const size_t end = value.find('\0', pos);
    if (end == std::string_view::npos || value.size() - end - 1 < 16) return -1;
    pos = end + 1 + 16;
  }
  return -1;
}

// A null-terminated string at the cursor; false if none within 256 bytes.
bool read_name(Cursor& c, std::string_view* out) {
  const size_t limit = std::min(c.s.size(), c.pos + 256);
  for (size_t i = c.pos; i < limit; ++i)
    if (c.s[i] == '\0') {
      *out = c.s.substr(c.pos, i - c.pos);
      c.pos = i + 1;
      return true;
    }
  return false;
}

}  // namespace

Status check_exr_headers(std::string_view head, const std::string& name) {
  if (head.size() < 8 || std::memcmp(head.data(), "\x76\x2f\x31\x01", 4) != 0)
    return make_error(ErrorCode::BadMagic, name + ": not an OpenEXR file (missing the 76 2f 31 01 magic)");
  const uint32_t flags = static_cast<uint32_t>(read_i32(head.data() + 4));
  const bool multi = (flags & kMultiPartFlag) != 0;
  Cursor c{head, 8};
  auto truncated = [&] {
    return make_error(ErrorCode::Truncated, name + ": the OpenEXR header ends early or is longer than " +
                                                std::to_string(kMaxExrHeaderBytes) + " bytes");
  };
  for (int part = 0; part < kMaxParts; ++part) {
    if (!c.has(1)) return truncated();
    if (c.s[c.pos] == '\0') {
      // An empty header: the end of a multi-part list (or a single-part
      // file without attributes, which OpenEXR refuses itself).
      return ok_status();
    }
    bool window_seen = false;
    while (true) {
      if (!c.has(1)) return truncated();
      if (c.s[c.pos] == '\0') {
        ++c.pos;
        break;
      }
      std::string_view attr, type;
      if (!read_name(c, &attr) || !read_name(c, &type) || !c.has(4)) return truncated();
      const int32_t size = read_i32(c.s.data() + c.pos);
      c.pos += 4;
      if (size < 0) return make_error(ErrorCode::InvalidData, name + ": OpenEXR attribute '" + std::string(attr) + "' has a negative size");
      if (!c.has(static_cast<size_t>(size))) return truncated();
      const std::string_view value = c.s.substr(c.pos, static_cast<size_t>(size));
      const int fixed = fixed_size(type);
      long long implied = fixed;
      if (type == "chlist") implied = channel_list_size(value);
      // preview: width, height (uint32 each), then width*height RGBA bytes.
      // (Sides above 65535 would overflow the product: certainly wrong.)
      if (type == "preview") {
        const uint64_t w = size < 8 ? 0 : static_cast<uint32_t>(read_i32(value.data()));
        const uint64_t h = size < 8 ? 0 : static_cast<uint32_t>(read_i32(value.data() + 4));
        implied = size < 8 ? -1 : (w > 65535 || h > 65535) ? INT64_MAX : static_cast<long long>(8 + 4 * w * h);
      }
      if (implied >= 0 && implied != size)
        return make_error(ErrorCode::InvalidData, name + ": OpenEXR attribute '" + std::string(attr) + "' of type '" +
                                                      std::string(type) + "' declares " + std::to_string(size) +
                                                      " bytes, its type implies " + std::to_string(implied));
      if (type == "chlist" && implied < 0)
        return make_error(ErrorCode::InvalidData, name + ": OpenEXR channel list '" + std::string(attr) +
                                                      "' does not end inside its " + std::to_string(size) + " bytes");
      if (attr == "dataWindow") {
        if (type != "box2i" || size != 16)
          return make_error(ErrorCode::InvalidData, name + ": OpenEXR dataWindow is not a 16-byte box2i");
        const char* p = c.s.data() + c.pos;
        // 64-bit: max - min + 1 overflows int32 for a hostile window.
        const long long w = static_cast<long long>(read_i32(p + 8)) - read_i32(p) + 1;
        const long long h = static_cast<long long>(read_i32(p + 12)) - read_i32(p + 4) + 1;
        if (w <= 0 || h <= 0 || w > kMaxImageDimension || h > kMaxImageDimension ||
            static_cast<unsigned long long>(w) * static_cast<unsigned long long>(h) > kMaxImagePixels)
          return make_error(ErrorCode::LimitExceeded,
                            name + ": data window " + std::to_string(w) + "x" + std::to_string(h) +
                                " is empty or exceeds the limit of " + std::to_string(kMaxImageDimension) +
                                " per side and " + std::to_string(kMaxImagePixels) + " pixels");
        window_seen = true;
      }
      c.pos += static_cast<size_t>(size);
    }
    if (!window_seen) return make_error(ErrorCode::InvalidData, name + ": an OpenEXR header has no dataWindow");
    if (!multi) return ok_status();
  }
  return make_error(ErrorCode::LimitExceeded, name + ": more than " + std::to_string(kMaxParts) + " OpenEXR parts");
}

}  // namespace wtex
