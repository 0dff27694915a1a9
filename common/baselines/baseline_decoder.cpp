#include "common/baselines/baseline_decoder.h"

#include <algorithm>

#include "common/baselines/eigen_texture_codec.h"
#include "common/baselines/jpeg2000_codec.h"
#include "common/container/zstd_frame.h"
#include "common/core/parallel.h"
#include "common/decode/albedo_codec.h"

namespace wtex::baselines {

namespace {

// Unused texel (x, y), x + y ≥ m, copies its mirror across the anti-diagonal.
void mirror_blocks(std::array<std::vector<float>, 3>& blocks, uint32_t m, size_t views) {
  for (auto& b : blocks)
    for (uint32_t x = 0; x < m; ++x)
      for (uint32_t y = 0; y < m; ++y) {
        if (x + y + 1 <= m) continue;
        const uint32_t sx = m - 1 - y, sy = m - 1 - x;
        std::copy_n(b.begin() + static_cast<std::ptrdiff_t>((static_cast<size_t>(sx) * m + sy) * views), views,
                    b.begin() + static_cast<std::ptrdiff_t>((static_cast<size_t>(x) * m + y) * views));
      }
}

class EigenTextureDecoder final : public BaselineDecoder {
 public:
  static Result<std::unique_ptr<BaselineDecoder>> make(const container::ContainerView& v, const std::string& name) {
    const container::EigenTextureParams& e = *v.eigen_texture;
    const std::string where = name + ": section eigen-texture";
    auto d = std::make_unique<EigenTextureDecoder>();
    d->m_ = e.patch_size;
    d->views_ = e.views;
    d->step_ = e.step;
    // A texel session's one face is a square patch: every texel is stored, none mirrored.
    d->square_ = !v.atlas.face_flags.empty() &&
                 std::all_of(v.atlas.face_flags.begin(), v.atlas.face_flags.end(),
                             [](uint32_t flags) { return (flags & container::kFaceSquarePatch) != 0; });
    d->order_ = used_texel_order(e.patch_size, d->square_);
    d->origins_ = v.atlas.origins;
    container::DiffuseParams mean;
    mean.codec = container::DiffuseCodec::Coded;
    mean.width = e.mean_width;
    mean.height = e.mean_height;
    mean.channels = 3;
    mean.coded_format = e.mean_format;
    mean.coded = e.mean;
    if (e.mean_format != decode::kAlbedoFormatDb2Tiles)
      return make_error(ErrorCode::Unsupported, where + ": mean coded with unknown format " + std::to_string(e.mean_format));
    auto rgb = decode::decode_coded_albedo(mean, where + " mean");
    if (!rgb.ok()) return rgb.error();
    d->mean_ = std::move(rgb.value());
    d->mean_width_ = e.mean_width;
    auto raw = container::zstd_decompress(e.stream, e.stream_raw_bytes, where);
    if (!raw.ok()) return raw.error();
    const uint32_t values = static_cast<uint32_t>(d->order_.size() * 3);
    auto faces = unpack_eigen_stream(raw.value(), e.face_count, e.views, values, e.component_count, where);
    if (!faces.ok()) return faces.error();
    d->faces_ = std::move(faces.value());
    return std::unique_ptr<BaselineDecoder>(std::move(d));
  }

  Status decode_face(size_t f, std::array<std::vector<float>, 3>& blocks) const override {
    const size_t G = views_, m = m_;
    for (auto& b : blocks) b.assign(m * m * G, 0.0f);
    const container::PatchOrigin o = origins_[f];
    // values j = t·3 + c over the used texels t; rows g.
    const size_t V = order_.size() * 3;
    std::vector<float> x(G * V);
    for (size_t t = 0; t < order_.size(); ++t) {
      const size_t ax = o.x + order_[t] % m, ay = o.y + order_[t] / m;
      for (int c = 0; c < 3; ++c) {
        const float mu = mean_[(ay * mean_width_ + ax) * 3 + c];
        for (size_t g = 0; g < G; ++g) x[g * V + t * 3 + c] = mu;
      }
    }
    for (const EigenComponent& k : faces_[f]) {
      const float bs = eigen_basis_step(k.scale_code);
      for (size_t g = 0; g < G; ++g) {
        const float a = static_cast<float>(k.coefficients[g]) * step_ * bs;
        if (a == 0.0f) continue;
        float* row = x.data() + g * V;
        for (size_t j = 0; j < V; ++j) row[j] += a * static_cast<float>(k.basis[j]);
      }
    }
    for (size_t t = 0; t < order_.size(); ++t) {
      const size_t tx = order_[t] % m, ty = order_[t] / m;
      for (int c = 0; c < 3; ++c)
        for (size_t g = 0; g < G; ++g) blocks[c][(tx * m + ty) * G + g] = x[g * V + t * 3 + c];
    }
    if (!square_) mirror_blocks(blocks, m_, G);
    return ok_status();
  }
  const char* method() const override { return "eigen-texture"; }

 private:
  bool square_ = false;
  uint32_t m_ = 0, views_ = 0, mean_width_ = 0;
  float step_ = 0;
  std::vector<uint32_t> order_;
  std::vector<container::PatchOrigin> origins_;
  std::vector<float> mean_;
  std::vector<EigenFace> faces_;
};

class Jpeg2000Decoder final : public BaselineDecoder {
 public:
  static Result<std::unique_ptr<BaselineDecoder>> make(const container::ContainerView& v, const std::string& name,
                                                       int threads) {
    const container::Jpeg2000Params& j = *v.jpeg2000;
    auto d = std::make_unique<Jpeg2000Decoder>();
    d->m_ = v.atlas.patch_size;
    d->width_ = j.width;
    d->height_ = j.height;
    d->scale_ = j.scale;
    d->origins_ = v.atlas.origins;
    d->views_.resize(j.codestreams.size());
    Status st = wtex::parallel_for_status(
        j.codestreams.size(),
        [&](size_t b, size_t e) -> Status {
          for (size_t g = b; g < e; ++g) {
            auto img = decode_j2k(j.codestreams[g], j.width, j.height, j.precision,
                                  name + ": section jpeg2000: view " + std::to_string(g));
            if (!img.ok()) return img.error();
            d->views_[g] = std::move(img.value().samples);
          }
          return ok_status();
        },
        threads);
    if (!st.ok()) return st.error();
    return std::unique_ptr<BaselineDecoder>(std::move(d));
  }

  Status decode_face(size_t f, std::array<std::vector<float>, 3>& blocks) const override {
    const size_t G = views_.size(), m = m_;
    const size_t plane = static_cast<size_t>(width_) * height_;
    const container::PatchOrigin o = origins_[f];
    for (int c = 0; c < 3; ++c) {
      blocks[c].assign(m * m * G, 0.0f);
      for (size_t x = 0; x < m; ++x)
        for (size_t y = 0; y < m; ++y)
          for (size_t g = 0; g < G; ++g)
            blocks[c][(x * m + y) * G + g] =
                static_cast<float>(views_[g][c * plane + (o.y + y) * width_ + o.x + x]) * scale_;
    }
    return ok_status();
  }
  const char* method() const override { return "jpeg2000"; }

 private:
  uint32_t m_ = 0, width_ = 0, height_ = 0;
  float scale_ = 0;
  std::vector<container::PatchOrigin> origins_;
  std::vector<std::vector<uint16_t>> views_;  // planar samples per view
};

}  // namespace

Result<std::unique_ptr<BaselineDecoder>> make_baseline_decoder(const container::ContainerView& v, const std::string& name,
                                                               int threads) {
  if (v.eigen_texture && v.jpeg2000)
    return make_error(ErrorCode::InvalidData, name + ": holds both an eigen-texture and a jpeg2000 section");
  if (v.eigen_texture) return EigenTextureDecoder::make(v, name);
  if (v.jpeg2000) return Jpeg2000Decoder::make(v, name, threads);
  return std::unique_ptr<BaselineDecoder>();
}

}  // namespace wtex::baselines
