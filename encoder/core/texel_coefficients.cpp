#include "encoder/core/texel_coefficients.h"

#include "common/core/parallel.h"
#include "common/wavelet/dwt.h"
#include "common/wavelet/dwt_fast.h"
#include "encoder/core/texel_stream.h"

namespace wtex::encoder {

namespace {

// Ts: the 1-D transform of each sampling axis on its own, as the separable
// decomposition's passes (transform_spec.h).
std::vector<double> transform_sampling(std::vector<double> b, const BlockTransform& t) {
  const Shape shape(t.padded.begin() + 2, t.padded.end());
  const std::vector<int> levels(t.spec.levels.begin() + 2, t.spec.levels.end());
  for (size_t a = 0; a < levels.size(); ++a) {
    if (levels[a] == 0) continue;
    std::vector<int> one(levels.size(), 0);
    one[a] = levels[a];
    // applies() checked that every length is a multiple of 2^levels.
    (void)wavelet::forward_fast(b.data(), shape, one, t.wavelet, 1);
  }
  return b;
}

// T2: the patch's 2-D transform of an m×m array laid out [x][y].
std::vector<double> transform_patch(std::vector<double> a, const BlockTransform& t) {
  const Shape shape{t.padded[0], t.padded[1]};
  const std::vector<int> levels{t.spec.levels[0], t.spec.levels[1]};
  (void)wavelet::forward_fast(a.data(), shape, levels, t.wavelet, 1);
  return a;
}

// S(g) and P(g) of one channel over the grid, for the texel session's
// one shared point and normal.
void grid_terms(const SampledSession& s, const SpecularLobe& lobe, uint32_t c, std::vector<double>& diffuse,
                std::vector<double>& specular) {
  const size_t G = s.grid.size();
  diffuse.assign(G, 0.0);
  specular.assign(G, 0.0);
  SpecularLobe unit = lobe;
  unit.ks = glm::vec3(1.0f);
  ObservationGeometry geo;
  for (size_t g = 0; g < G; ++g) {
    observation_geometry(s.geometry.position[0], s.geometry.normal[0], s.setup.view_centres[s.grid.points[g].view],
                         s.setup.lights[g], nullptr, lobe.model, lobe.eta, geo);
    diffuse[g] = geo.diffuse_shading[c];
    specular[g] = evaluate_specular(unit, geo)[c];
  }
}

}  // namespace

bool TexelCoefficients::applies(const SampledSession& s, const BlockTransform& t) {
  const auto* stream = dynamic_cast<const TexelStream*>(s.texel_stream.get());
  return stream && stream->masked_samples() == 0 && t.decomposition == container::BlockDecomposition::Separable &&
         t.padded == t.spec.shape;
}

Result<TexelCoefficients> TexelCoefficients::build(const SampledSession& s, const BlockTransform& t, int threads) {
  TexelCoefficients out;
  out.session_ = &s;
  out.transform_ = &t;
  out.threads_ = threads;
  static const std::vector<glm::vec3> unused;  // Input blocks never read the albedo
  ResidualContext input;
  input.setup = &s.setup;
  input.albedo = &unused;
  input.content = BlockContent::Input;
  std::vector<float> blocks[3];
  std::vector<uint8_t> present;
  for (uint32_t c = 0; c < 3; ++c) {
    std::array<bool, 3> which{};
    which[c] = true;
    WTEX_TRY(build_face_blocks(input, s.samples(), 0, blocks, present, which));
    auto coefficients = forward_block(t, std::move(blocks[c]), threads);
    if (!coefficients.ok()) return coefficients.error();
    out.input_[c] = std::move(coefficients.value());
  }
  return out;
}

Result<Tensor<float>> TexelCoefficients::coefficients(uint32_t c, const ResidualContext& ctx) const {
  Tensor<float> r = input_[c];
  if (ctx.content == BlockContent::Input) return r;
  const BlockTransform& t = *transform_;
  const size_t m = t.padded[0], texels = m * t.padded[1];
  std::vector<double> kd(texels), ones(texels, 1.0), diffuse, specular;
  for (size_t x = 0; x < m; ++x)
    for (size_t y = 0; y < t.padded[1]; ++y) kd[x * t.padded[1] + y] = (*ctx.albedo)[y * m + x][c];  // texel y·m + x
  grid_terms(*session_, ctx.lobe, c, diffuse, specular);
  const std::vector<double> a = transform_patch(std::move(kd), t), b = transform_sampling(std::move(diffuse), t);
  const std::vector<double> p = transform_patch(std::move(ones), t), q = transform_sampling(std::move(specular), t);
  const double ks = ctx.lobe.model == SpecularModel::None ? 0.0 : ctx.lobe.ks[c];
  const size_t S = b.size();
  wtex::parallel_for(
      texels,
      [&](size_t begin, size_t end) {
        for (size_t xy = begin; xy < end; ++xy) {
          float* row = r.data() + xy * S;
          const double ad = a[xy], pd = ks * p[xy];
          for (size_t s = 0; s < S; ++s) row[s] = static_cast<float>(row[s] - ad * b[s] - pd * q[s]);
        }
      },
      threads_);
  return r;
}

}  // namespace wtex::encoder
