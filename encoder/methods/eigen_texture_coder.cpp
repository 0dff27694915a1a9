#include "encoder/methods/eigen_texture_coder.h"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <optional>

#include "common/baselines/eigen_texture_codec.h"
#include "common/container/zstd_frame.h"
#include "common/core/parallel.h"
#include "common/decode/albedo_codec.h"
#include "encoder/methods/baseline_common.h"

namespace wtex::encoder {

namespace {

using baselines::EigenComponent;
using baselines::EigenFace;

constexpr int kZstdLevel = 9;

// Everything about the layout of one face's matrix.
struct Shape {
  uint32_t m = 0;
  bool square = false;          // a texel session's square patch: every texel used
  size_t views = 0;             // rows G
  std::vector<uint32_t> order;  // used texels, stream order (y·m + x)
  std::vector<int> index_of;    // y·m + x → position in `order`, −1 for unused texels
  size_t values() const { return order.size() * 3; }  // columns V
};

Shape make_shape(const SampledSession& in) {
  Shape s;
  s.m = static_cast<uint32_t>(in.geometry.atlas.patch_size);
  s.views = in.grid.size();
  s.square = in.geometry.atlas.square_patches;
  s.order = baselines::used_texel_order(s.m, s.square);
  s.index_of.assign(static_cast<size_t>(s.m) * s.m, -1);
  for (size_t t = 0; t < s.order.size(); ++t) s.index_of[s.order[t]] = static_cast<int>(t);
  return s;
}

// The face's filled input as a G × V matrix, column j = t·3 + c.
Result<Eigen::MatrixXd> face_matrix(const SampledSession& in, const Shape& sh, size_t f) {
  std::vector<float> blocks[3];
  WTEX_TRY(baseline_face_input(in, f, blocks));
  const size_t G = sh.views;
  Eigen::MatrixXd x(G, sh.values());
  for (size_t t = 0; t < sh.order.size(); ++t) {
    const size_t tx = sh.order[t] % sh.m, ty = sh.order[t] / sh.m;
    for (int c = 0; c < 3; ++c)
      for (size_t g = 0; g < G; ++g) x(g, t * 3 + c) = blocks[c][(tx * sh.m + ty) * G + g];
  }
  return x;
}

// Rough bits of one quantized integer after varints and zstd: only the
// relative cost of components matters, the size search corrects the scale.
double estimated_bits(int32_t q) {
  if (q == 0) return 0.6;
  return 2.5 + 2.0 * std::log2(static_cast<double>(std::abs(static_cast<int64_t>(q))));
}

struct Candidate {
  double gain = 0;   // squared error removed (linear units²)
  double bytes = 0;  // estimated stored bytes
};

// One principal component of a face: its squared singular value and the
// unit vectors u over the views (rows) and v over the values (columns).
struct Principal {
  double lambda = 0;  // s²
  Eigen::VectorXd u, v;
};

// The components in order of decreasing singular value, from the small side
// of the SVD: the G × G Gram matrix r rᵀ when the views are fewer than the
// values (36 views, 408 values for m = 16), else the V × V matrix rᵀ r (a
// texel session's 262,144 grid points over 768 values). Its eigenvalues are
// the squared singular values either way. Components are formed on demand:
// a caller usually stops after a few.
class PrincipalComponents {
 public:
  explicit PrincipalComponents(const Eigen::MatrixXd& r)
      : r_(r), wide_(r.rows() <= r.cols()),
        gram_(wide_ ? Eigen::MatrixXd(r * r.transpose()) : Eigen::MatrixXd(r.transpose() * r)), es_(gram_) {}

  size_t size() const { return es_.info() == Eigen::Success ? static_cast<size_t>(gram_.rows()) : 0; }

  // Component i (0 = largest), or nothing once the matrix's rank leaves only
  // rounding noise.
  std::optional<Principal> component(size_t i) const {
    const Eigen::Index col = static_cast<Eigen::Index>(size() - 1 - i);  // ascending order: last is largest
    Principal p;
    p.lambda = es_.eigenvalues()(col);
    // sqrt and the divisions below need a clearly positive eigenvalue; the
    // rest is numerical noise of a rank-deficient matrix.
    if (!(p.lambda > 1e-18 * std::max(1.0, gram_.trace()))) return std::nullopt;
    const double s = std::sqrt(p.lambda);
    if (wide_) {
      p.u = es_.eigenvectors().col(col);
      p.v = r_.transpose() * p.u / s;  // unit basis vector over the values
    } else {
      p.v = es_.eigenvectors().col(col);
      p.u = r_ * p.v / s;  // unit vector over the views
    }
    return p;
  }

 private:
  const Eigen::MatrixXd& r_;
  bool wide_;
  Eigen::MatrixXd gram_;
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es_;
};

// PCA of (input − decoded mean), components in order of decreasing
// singular value, quantized at `step`. With `kept`, only the first `limit`
// components are quantized into it; with `candidates`, every useful
// component's gain and cost are recorded.
void face_pca(const Eigen::MatrixXd& r, double step, size_t limit, EigenFace* kept, std::vector<Candidate>* candidates) {
  const size_t G = static_cast<size_t>(r.rows()), V = static_cast<size_t>(r.cols());
  const double noise = static_cast<double>(G + V) * step * step / 12.0;  // quantization error a component adds
  const PrincipalComponents pcs(r);
  const size_t n = std::min(limit, pcs.size());
  for (size_t i = 0; i < n; ++i) {
    const std::optional<Principal> component = pcs.component(i);
    if (!component) break;
    const Principal& pc = *component;
    const double s = std::sqrt(pc.lambda);  // lambda > 0 (PrincipalComponents::component)
    EigenComponent c;
    c.scale_code = static_cast<int32_t>(std::lround(16.0 * std::log2(s / step)));  // s, step > 0
    const double bs = baselines::eigen_basis_step(c.scale_code);
    c.coefficients.resize(G);
    c.basis.resize(V);
    double bits = 16;  // scale code and count
    bool any = false;
    for (size_t g = 0; g < G; ++g) {
      c.coefficients[g] = static_cast<int32_t>(std::lround(s * pc.u(static_cast<Eigen::Index>(g)) / step));
      any |= c.coefficients[g] != 0;
      bits += estimated_bits(c.coefficients[g]);
    }
    for (size_t j = 0; j < V; ++j) {
      // bs > 0 (a power of two times step); the clamp keeps a far-off scale code in 32 bits.
      c.basis[j] = static_cast<int32_t>(std::clamp(std::round(pc.v(static_cast<Eigen::Index>(j)) / bs), -2.0e9, 2.0e9));
      bits += estimated_bits(c.basis[j]);
    }
    const double gain = pc.lambda - noise;
    if (candidates) {
      if (!any || !(gain > 0)) break;  // later components are smaller still
      candidates->push_back({gain, bits / 8.0});
    }
    if (kept) kept->push_back(std::move(c));  // with candidates: exactly the useful ones
  }
}

// The eigen-vectors each face keeps for a byte budget: the greedy global
// order by gain per byte. Within a face a component follows its
// predecessors, so ratios are made non-increasing along each face first
// (then a prefix of the global order is a valid choice).
struct Ranked {
  double ratio;
  uint32_t face, k;
  double bytes;
};

std::vector<Ranked> rank_candidates(const std::vector<std::vector<Candidate>>& cands) {
  std::vector<Ranked> all;
  for (size_t f = 0; f < cands.size(); ++f) {
    double prev = std::numeric_limits<double>::infinity();
    for (size_t k = 0; k < cands[f].size(); ++k) {
      const double r = cands[f][k].gain / std::max(1e-9, cands[f][k].bytes);  // bytes > 0 (16 bits at least)
      prev = std::min(prev, r);
      all.push_back({prev, static_cast<uint32_t>(f), static_cast<uint32_t>(k), cands[f][k].bytes});
    }
  }
  std::stable_sort(all.begin(), all.end(), [](const Ranked& a, const Ranked& b) {
    return a.ratio > b.ratio || (a.ratio == b.ratio && (a.face < b.face || (a.face == b.face && a.k < b.k)));
  });
  return all;
}

// Counts per face for the first `n` ranked components, or the prefix whose
// estimated bytes reach `budget` (n = SIZE_MAX).
std::vector<uint32_t> counts_for(const std::vector<Ranked>& ranked, size_t faces, double budget, size_t n) {
  std::vector<uint32_t> k(faces, 0);
  double used = 0;
  for (size_t i = 0; i < ranked.size() && i < n; ++i) {
    if (n == std::numeric_limits<size_t>::max()) {
      if (used + ranked[i].bytes > budget) break;
      used += ranked[i].bytes;
    }
    k[ranked[i].face] = std::max(k[ranked[i].face], ranked[i].k + 1);
  }
  return k;
}

}  // namespace

// One step's coded mean and its ranked candidates (one PCA per face and
// step; the size search then only selects and serializes).
struct EigenTextureCoder::Prepared {
  double step = 0, mean_factor = 1;
  container::EigenTextureParams section;
  std::vector<EigenFace> stored;
  std::vector<Ranked> ranked;
};

EigenTextureCoder::EigenTextureCoder(const SampledSession& in, ContainerParts base, int threads, TraceFn trace)
    : in_(in), base_(std::move(base)), threads_(threads), trace_(std::move(trace)) {}

Status EigenTextureCoder::compute_means() {
  const Shape shape = make_shape(in_);
  const size_t faces = in_.geometry.atlas.faces, V = shape.values();
  means_.assign(faces * V, 0.0f);
  return wtex::parallel_for_status(
      faces,
      [&](size_t b, size_t e) -> Status {
        for (size_t f = b; f < e; ++f) {
          auto x = face_matrix(in_, shape, f);
          if (!x.ok()) return x.error();
          const Eigen::VectorXd mu = x->colwise().mean();
          for (size_t j = 0; j < V; ++j) means_[f * V + j] = static_cast<float>(mu(static_cast<Eigen::Index>(j)));
        }
        return ok_status();
      },
      threads_);
}

Result<EigenTextureCoder::Prepared> EigenTextureCoder::prepare_step(double step, double mean_factor) {
  const Shape shape = make_shape(in_);
  const size_t faces = in_.geometry.atlas.faces, V = shape.values(), G = shape.views;
  Prepared p;
  p.step = step;
  p.mean_factor = mean_factor;
  container::EigenTextureParams& e = p.section;
  e.face_count = static_cast<uint32_t>(faces);
  e.patch_size = shape.m;
  e.views = static_cast<uint32_t>(G);
  e.channels = 3;
  e.step = static_cast<float>(step);
  std::vector<float> mean_hat;
  // Each mean value feeds all G rows, so at step Δ/√G its error per stored
  // value matches that of a component value at Δ (equal slopes); the
  // search also tries a factor either side, since at low rates the dead
  // zone breaks that rule.
  WTEX_TRY(code_mean(step * mean_factor / std::sqrt(static_cast<double>(G)), mean_hat, p));  // G >= 1
  // Candidates: every useful component of every face, quantized, with its
  // gain and estimated cost.
  std::vector<std::vector<Candidate>> cands(faces);
  p.stored.resize(faces);
  WTEX_TRY(wtex::parallel_for_status(
      faces,
      [&](size_t b, size_t en) -> Status {
        for (size_t f = b; f < en; ++f) {
          auto x = face_matrix(in_, shape, f);
          if (!x.ok()) return x.error();
          for (Eigen::Index j = 0; j < x->cols(); ++j)
            x->col(j).array() -= static_cast<double>(mean_hat[f * V + static_cast<size_t>(j)]);
          face_pca(x.value(), step, G, &p.stored[f], &cands[f]);
        }
        return ok_status();
      },
      threads_));
  p.ranked = rank_candidates(cands);
  return p;
}

Result<BuiltContainer> EigenTextureCoder::build(Prepared& p, const std::vector<uint32_t>& k,
                                                uint64_t& components) const {
  const size_t faces = p.stored.size();
  const uint32_t G = p.section.views;
  const uint32_t V = static_cast<uint32_t>(make_shape(in_).values());
  std::vector<EigenFace> sel(faces);
  uint64_t total = 0;
  for (size_t f = 0; f < faces; ++f) {
    const size_t n = std::min<size_t>(k[f], p.stored[f].size());
    sel[f].assign(p.stored[f].begin(), p.stored[f].begin() + static_cast<std::ptrdiff_t>(n));
    total += n;
  }
  auto raw = baselines::pack_eigen_stream(sel, G, V);
  if (!raw.ok()) return raw.error();
  auto z = container::zstd_compress(raw.value(), kZstdLevel);
  if (!z.ok()) return z.error();
  container::EigenTextureParams& e = p.section;
  e.component_count = static_cast<uint32_t>(total);
  e.stream_raw_bytes = raw->size();
  e.stream = std::move(z.value());
  ContainerParts parts = base_;
  parts.contents.eigen_texture = e;
  components = total;
  return build_baseline_file(parts);
}

Status EigenTextureCoder::score(StepResult& res) const {
  auto psnr = score_baseline_file(in_, res.file->file, threads_);
  if (!psnr.ok()) return psnr.error();
  res.psnr_db = psnr.value();
  return ok_status();
}

Result<StepResult> EigenTextureCoder::run_count(double step, uint64_t count, int&) {
  auto p = prepare_step(step, 1.0);
  if (!p.ok()) return p.error();
  StepResult res;
  const std::vector<uint32_t> k = counts_for(p->ranked, p->stored.size(), 0, count);
  auto file = build(p.value(), k, res.components);
  if (!file.ok()) return file.error();
  res.file = std::move(file.value());
  WTEX_TRY(score(res));
  return res;
}

Result<StepResult> EigenTextureCoder::run_to_size(double step, double mean_factor, const EigenSizeSearch& size,
                                                  int& iterations) {
  auto prepared = prepare_step(step, mean_factor);
  if (!prepared.ok()) return prepared.error();
  Prepared& p = prepared.value();
  const size_t faces = p.stored.size();
  const double target_bytes = size.target_bytes;
  StepResult res;
  uint64_t none_kept = 0;
  auto empty = build(p, std::vector<uint32_t>(faces, 0), none_kept);
  if (!empty.ok()) return empty.error();
  const double fixed = static_cast<double>(empty->container_bytes());
  // No room left for any eigen-vector: a coarser step must code the mean.
  if (fixed > target_bytes * (1 - size.size_tolerance / 2)) {
    res.status = StepResult::Status::MeanTooLarge;
    res.note = "the coded mean alone takes " + std::to_string(empty->container_bytes()) + " bytes";
    return res;
  }
  double all_bytes = 0;
  for (const Ranked& r : p.ranked) all_bytes += r.bytes;
  double budget = std::max(0.0, target_bytes - fixed);  // estimated bytes of components
  double best_miss = std::numeric_limits<double>::infinity();
  // Budgets known to give too small / too large a file: the proportional
  // correction is kept inside them, and bisects once it would leave.
  double under = 0, over = std::numeric_limits<double>::infinity();
  for (int it = 0; it < 12; ++it) {
    ++iterations;
    const std::vector<uint32_t> k = counts_for(p.ranked, faces, budget, std::numeric_limits<size_t>::max());
    uint64_t components = 0;
    auto file = build(p, k, components);
    if (!file.ok()) return file.error();
    const double bytes = static_cast<double>(file->container_bytes());
    const double miss = bytes / target_bytes - 1.0;  // target > 0
    if (trace_) {
      char line[192];
      std::snprintf(line, sizeof line,
                    "eigen-texture step %.4g/255 mean x%g try %d: estimate %.0f, %llu eigen-vectors, container %.0f "
                    "(%+.2f%%)",
                    step * 255, mean_factor, it, budget, static_cast<unsigned long long>(components), bytes,
                    100 * miss);
      trace_(line);
    }
    if (std::fabs(miss) < best_miss) {
      best_miss = std::fabs(miss);
      res.file = std::move(file.value());
      res.components = components;
    }
    if (best_miss <= size.size_tolerance / 2) break;
    if (miss < 0 && budget >= all_bytes) {  // everything is in and it is still short
      res.holds_everything = std::fabs(miss) == best_miss;  // the file kept is this one
      break;
    }
    if (miss < 0) under = std::max(under, budget);
    else over = std::min(over, budget);
    const double comp = bytes - fixed;
    // Real bytes per estimated byte, measured; with nothing kept yet, double.
    double next = comp > 0 ? budget * (target_bytes - fixed) / comp : std::max(budget * 2, 64.0);
    // Once bracketed, bisect: the proportional step alone hopped between the
    // bracket's two ends (fish at 20:1, 32/255: -4.1% and +4.7% for all 12
    // tries), so a step that fits was never found and the walk settled on a
    // worse one.
    if (under > 0 && std::isfinite(over)) next = 0.5 * (under + over);
    else if (!(next > under && next < over)) next = std::isfinite(over) ? 0.5 * (under + over) : std::max(budget * 2, 64.0);
    if (!(std::fabs(next - budget) > 0.5)) break;  // one estimated byte apart: the selection cannot change
    budget = next;
  }
  if (best_miss > size.size_tolerance && !(size.accept_short && res.holds_everything)) {
    res.status = StepResult::Status::CannotFill;
    res.note = "every eigen-vector at this step gives " + std::to_string(res.file ? res.file->container_bytes() : 0) +
               " bytes";
    return res;
  }
  WTEX_TRY(score(res));
  return res;
}

// The means as an atlas (unused halves mirrored, as the albedo), coded and
// decoded: the components are fitted to what the decoder will see.
Status EigenTextureCoder::code_mean(double mean_step, std::vector<float>& mean_hat, Prepared& p) const {
  const Shape shape = make_shape(in_);
  const AtlasLayout& atlas = in_.geometry.atlas;
  const uint32_t w = static_cast<uint32_t>(atlas.width()), h = static_cast<uint32_t>(atlas.height());
  const size_t m = shape.m, V = shape.values();
  std::vector<float> rgb(static_cast<size_t>(w) * h * 3, 0.0f);
  for (size_t f = 0; f < atlas.faces; ++f) {
    const glm::ivec2 o = atlas.patch_origin(f);
    for (size_t y = 0; y < m; ++y)
      for (size_t x = 0; x < m; ++x) {
        const glm::ivec2 src = shape.square ? glm::ivec2(static_cast<int>(x), static_cast<int>(y))
                                            : mirror_texel(static_cast<int>(x), static_cast<int>(y), static_cast<int>(m));
        const int t = shape.index_of[static_cast<size_t>(src.y) * m + static_cast<size_t>(src.x)];
        for (int c = 0; c < 3; ++c)
          rgb[((o.y + y) * w + o.x + x) * 3 + c] = means_[f * V + static_cast<size_t>(t) * 3 + c];
      }
  }
  decode::AlbedoCodingOptions co;
  co.tile = shape.m;
  co.step = static_cast<float>(mean_step);
  auto coded = decode::encode_albedo(rgb, w, h, co);
  if (!coded.ok()) return coded.error();
  auto decoded = decode::decode_coded_albedo(coded.value(), "eigen-texture mean (writing)");
  if (!decoded.ok()) return decoded.error();
  mean_hat.assign(atlas.faces * V, 0.0f);
  for (size_t f = 0; f < atlas.faces; ++f) {
    const glm::ivec2 o = atlas.patch_origin(f);
    for (size_t t = 0; t < shape.order.size(); ++t) {
      const size_t ax = o.x + shape.order[t] % m, ay = o.y + shape.order[t] / m;
      for (int c = 0; c < 3; ++c) mean_hat[f * V + t * 3 + c] = decoded.value()[(ay * w + ax) * 3 + c];
    }
  }
  container::EigenTextureParams& e = p.section;
  e.mean_format = coded->coded_format;
  e.mean_width = w;
  e.mean_height = h;
  e.mean = std::move(coded->coded);
  return ok_status();
}

}  // namespace wtex::encoder
