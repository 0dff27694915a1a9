#include "common/container/jpeg2000_section.h"

#include <cmath>

#include "common/container/byte_io.h"
#include "common/container/limits.h"

namespace wtex::container {

namespace {

Error bad(ErrorCode code, const std::string& where, const std::string& what) {
  return make_error(code, where + ": " + what);
}

struct StreamRecord {
  uint64_t offset;
  uint64_t size;
};
static_assert(sizeof(StreamRecord) == 16);

Status validate_fields(uint32_t views, uint32_t w, uint32_t h, uint32_t channels, uint32_t precision, float scale,
                       const std::string& where, ErrorCode code) {
  if (views == 0 || views > limits::kMaxAxisValues)
    return bad(code, where, "JPEG 2000 view count " + std::to_string(views) + " is not in 1..65536");
  if (w == 0 || h == 0 || w > limits::kMaxAtlasSide || h > limits::kMaxAtlasSide)
    return bad(code, where, "JPEG 2000 atlas " + std::to_string(w) + "x" + std::to_string(h) +
                                " is not in 1..65536 per side");
  if (channels != 3) return bad(code, where, "JPEG 2000 component count " + std::to_string(channels) + " is not 3");
  if (precision < 1 || precision > 16)
    return bad(code, where, "JPEG 2000 precision " + std::to_string(precision) + " is not in 1..16 bits");
  if (!std::isfinite(scale) || !(scale > 0)) return bad(code, where, "JPEG 2000 sample scale is not a positive number");
  return ok_status();
}

}  // namespace

Result<std::vector<uint8_t>> serialize_jpeg2000(const Jpeg2000Params& p) {
  const std::string where = "jpeg2000";
  WTEX_TRY(validate_fields(static_cast<uint32_t>(p.codestreams.size()), p.width, p.height, p.channels, p.precision,
                           p.scale, where, ErrorCode::InvalidArgument));
  for (size_t v = 0; v < p.codestreams.size(); ++v)
    if (p.codestreams[v].empty()) return bad(ErrorCode::InvalidArgument, where, "codestream " + std::to_string(v) + " is empty");
  Jpeg2000Header h{};
  h.header_bytes = sizeof(Jpeg2000Header);
  h.views = static_cast<uint32_t>(p.codestreams.size());
  h.width = p.width;
  h.height = p.height;
  h.channels = p.channels;
  h.precision = p.precision;
  h.scale = p.scale;
  PayloadBuilder b(sizeof(Jpeg2000Header));
  std::vector<StreamRecord> table(p.codestreams.size(), StreamRecord{0, 0});
  h.table_offset = b.append_array(table);  // filled below, once the offsets are known
  for (size_t v = 0; v < p.codestreams.size(); ++v) {
    table[v].offset = b.append_array(p.codestreams[v]);
    table[v].size = p.codestreams[v].size();
  }
  b.set_header(h);
  std::vector<uint8_t> bytes = b.take();
  std::memcpy(bytes.data() + h.table_offset, table.data(), table.size() * sizeof(StreamRecord));
  return bytes;
}

Result<Jpeg2000Params> parse_jpeg2000(std::span<const uint8_t> payload, const std::string& where) {
  auto hr = load_payload_header<Jpeg2000Header>(payload, where);
  if (!hr) return hr.error();
  const Jpeg2000Header& h = *hr;
  WTEX_TRY(validate_fields(h.views, h.width, h.height, h.channels, h.precision, h.scale, where, ErrorCode::InvalidData));
  WTEX_TRY(check_array(payload, h.header_bytes, h.table_offset, h.views, sizeof(StreamRecord), where,
                       "JPEG 2000 codestream table"));
  Jpeg2000Params p;
  p.width = h.width;
  p.height = h.height;
  p.channels = h.channels;
  p.precision = h.precision;
  p.scale = h.scale;
  p.codestreams.resize(h.views);
  for (uint32_t v = 0; v < h.views; ++v) {
    const auto r = load_record<StreamRecord>(payload.data() + h.table_offset + v * sizeof(StreamRecord));
    const std::string what = "JPEG 2000 codestream " + std::to_string(v);
    WTEX_TRY(check_array(payload, h.header_bytes, r.offset, r.size, 1, where, what.c_str()));
    if (r.size == 0) return bad(ErrorCode::InvalidData, where, what + " is empty");
    p.codestreams[v].assign(payload.data() + r.offset, payload.data() + r.offset + r.size);
  }
  return p;
}

}  // namespace wtex::container
