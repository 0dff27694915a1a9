#include "common/baselines/eigen_texture_codec.h"

#include <limits>

#include "common/container/varint.h"

namespace wtex::baselines {

using container::put_varint;
using container::unzigzag;
using container::zigzag;

std::vector<uint32_t> used_texel_order(uint32_t m, bool square) {
  std::vector<uint32_t> order;
  order.reserve(square ? static_cast<size_t>(m) * m : static_cast<size_t>(m) * (m + 1) / 2);
  for (uint32_t y = 0; y < m; ++y)
    for (uint32_t x = 0; x < m && (square || x + y + 1 <= m); ++x) order.push_back(y * m + x);
  return order;
}

Result<std::vector<uint8_t>> pack_eigen_stream(const std::vector<EigenFace>& faces, uint32_t views, uint32_t values) {
  std::vector<uint8_t> out;
  for (const EigenFace& f : faces) put_varint(out, f.size());
  for (const EigenFace& f : faces)
    for (const EigenComponent& c : f) {
      if (c.coefficients.size() != views || c.basis.size() != values)
        return make_error(ErrorCode::InvalidArgument, "eigen-texture component with " +
                                                          std::to_string(c.coefficients.size()) + " coefficients and " +
                                                          std::to_string(c.basis.size()) + " basis values, not " +
                                                          std::to_string(views) + " and " + std::to_string(values));
      put_varint(out, zigzag(c.scale_code));
    }
  for (const EigenFace& f : faces)
    for (const EigenComponent& c : f)
      for (int32_t v : c.coefficients) put_varint(out, zigzag(v));
  for (const EigenFace& f : faces)
    for (const EigenComponent& c : f)
      for (int32_t v : c.basis) put_varint(out, zigzag(v));
  return out;
}

Result<std::vector<EigenFace>> unpack_eigen_stream(std::span<const uint8_t> raw, uint32_t face_count, uint32_t views,
                                                   uint32_t values, uint32_t component_count, const std::string& where) {
  auto bad = [&](const std::string& what) { return make_error(ErrorCode::InvalidData, where + ": " + what); };
  container::VarintReader r(raw);
  std::vector<EigenFace> faces(face_count);
  uint64_t total = 0;
  for (EigenFace& f : faces) {
    uint64_t k = 0;
    if (!r.read(k)) return bad("eigen-texture stream ends inside the component counts");
    // A face has at most `views` independent components.
    if (k > views) return bad("a face keeps " + std::to_string(k) + " eigen-vectors, more than its " +
                              std::to_string(views) + " views");
    total += k;
    if (total > component_count) break;
    f.resize(k);
  }
  if (total != component_count)
    return bad("the stream holds " + std::to_string(total) + " eigen-vectors, not the declared " +
               std::to_string(component_count));
  // Each value takes at least one byte: refuse counts the stream cannot hold
  // before allocating for them.
  const uint64_t need = total * (1ull + views + values);
  if (need > r.remaining()) return bad("eigen-texture stream is too short for its " + std::to_string(total) + " eigen-vectors");
  auto read_int = [&](int32_t& v) {
    uint64_t z = 0;
    if (!r.read(z)) return false;
    const int64_t s = unzigzag(z);
    if (s < std::numeric_limits<int32_t>::min() || s > std::numeric_limits<int32_t>::max()) return false;
    v = static_cast<int32_t>(s);
    return true;
  };
  for (EigenFace& f : faces)
    for (EigenComponent& c : f)
      if (!read_int(c.scale_code)) return bad("eigen-texture stream ends inside the scale codes, or a code exceeds 32 bits");
  for (EigenFace& f : faces)
    for (EigenComponent& c : f) {
      c.coefficients.resize(views);
      for (int32_t& v : c.coefficients)
        if (!read_int(v)) return bad("eigen-texture stream ends inside the coefficients, or one exceeds 32 bits");
    }
  for (EigenFace& f : faces)
    for (EigenComponent& c : f) {
      c.basis.resize(values);
      for (int32_t& v : c.basis)
        if (!read_int(v)) return bad("eigen-texture stream ends inside the basis values, or one exceeds 32 bits");
    }
  if (r.remaining() != 0) return bad(std::to_string(r.remaining()) + " bytes follow the eigen-texture stream");
  return faces;
}

}  // namespace wtex::baselines
