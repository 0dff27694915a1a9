#include "encoder/core/residual_blocks.h"

#include <algorithm>

#include "encoder/core/residual_fill.h"

namespace wtex::encoder {

namespace {

size_t texel_index(const ResidualContext& ctx, size_t face, const CachedSample& s) {
  return ctx.setup->geometry->atlas.first_texel(face) + s.texel;
}

// The model's sum at a sample from its terms: the same float operations as
// model_at, so a held term gives the bits a computed one gives.
glm::vec3 model_from_terms(const ResidualContext& ctx, size_t face, const CachedSample& s, const SampleTerms& t) {
  return (*ctx.albedo)[texel_index(ctx, face, s)] * t.shading + t.specular;
}

}  // namespace

SampleTerms sample_terms_at(const ResidualContext& ctx, size_t face, const CachedSample& s, ObservationGeometry& g) {
  const SamplerSetup& su = *ctx.setup;
  const size_t gi = texel_index(ctx, face, s);
  const GridPoint& gp = su.grid->points[s.grid];
  observation_geometry(su.geometry->position[gi], su.geometry->normal[gi], su.view_centres[gp.view],
                       su.lights[s.grid], nullptr, ctx.lobe.model, ctx.lobe.eta, g);
  return {g.diffuse_shading, evaluate_specular(ctx.lobe, g)};
}

ModelParts model_parts_at(const ResidualContext& ctx, size_t face, const CachedSample& s, ObservationGeometry& g) {
  const SampleTerms t = sample_terms_at(ctx, face, s, g);
  return {(*ctx.albedo)[texel_index(ctx, face, s)] * t.shading, t.specular};
}

glm::vec3 model_at(const ResidualContext& ctx, size_t face, const CachedSample& s, ObservationGeometry& g) {
  const ModelParts p = model_parts_at(ctx, face, s, g);
  return p.diffuse + p.specular;  // evaluate_reflection's sum
}

void scatter_samples(const ResidualContext& ctx, size_t face, const std::vector<CachedSample>& samples,
                     const ChannelBlocks& blocks, std::vector<uint8_t>& present) {
  const SamplerSetup& su = *ctx.setup;
  const int m = su.geometry->atlas.side(face);
  const size_t G = su.grid->size();
  ObservationGeometry geo;
  // Terms held for this face are in the order of its samples.
  const std::vector<SampleTerms>* terms =
      ctx.terms && ctx.terms->held() && ctx.terms->face(face).size() == samples.size() ? &ctx.terms->face(face)
                                                                                       : nullptr;
  for (size_t i = 0; i < samples.size(); ++i) {
    const CachedSample& s = samples[i];
    const int x = static_cast<int>(s.texel % static_cast<uint32_t>(m));
    const int y = static_cast<int>(s.texel / static_cast<uint32_t>(m));
    const size_t o = (static_cast<size_t>(x) * m + y) * G + s.grid;
    glm::vec3 v = s.total();
    if (ctx.content == BlockContent::Residual)
      v -= terms ? model_from_terms(ctx, face, s, (*terms)[i]) : model_at(ctx, face, s, geo);
    for (int c = 0; c < 3; ++c)
      if (blocks[c]) (*blocks[c])[o] = v[c];
    present[o] = 1;
  }
}

Status build_face_blocks(const ResidualContext& ctx, const SampleStore& samples, size_t face,
                         std::vector<float> (&out)[3], std::vector<uint8_t>& present, std::array<bool, 3> which) {
  const SamplerSetup& su = *ctx.setup;
  const AtlasLayout& atlas = su.geometry->atlas;
  const int m = atlas.side(face);
  const size_t G = su.grid->size();
  const size_t n = static_cast<size_t>(m) * m * G;
  ChannelBlocks blocks{};
  for (int c = 0; c < 3; ++c) {
    if (!which[c]) {
      out[c].clear();
      continue;
    }
    out[c].assign(n, 0.0f);
    blocks[c] = &out[c];
  }
  present.assign(n, 0);
  WTEX_TRY(samples.scatter(ctx, face, blocks, present));
  std::vector<uint8_t> mask(G);
  for (int x = 0; x < m; ++x)
    for (int y = 0; y < m; ++y) {
      if (!atlas.texel_used(x, y, m)) continue;
      const size_t base = (static_cast<size_t>(x) * m + y) * G;
      for (int c = 0; c < 3; ++c) {
        if (!blocks[c]) continue;
        std::copy(present.begin() + static_cast<std::ptrdiff_t>(base),
                  present.begin() + static_cast<std::ptrdiff_t>(base + G), mask.begin());
        fill_sampling_gaps(out[c].data() + base, mask, su.grid->axis_sizes, su.grid->periodic);
      }
    }
  if (!atlas.square_patches)
    for (int c = 0; c < 3; ++c)
      if (blocks[c]) mirror_unused_half(out[c].data(), m, G);
  return ok_status();
}

}  // namespace wtex::encoder
