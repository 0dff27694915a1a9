#include "encoder/core/texel_stream.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <numbers>

#include "common/core/parallel.h"
#include "common/tensor/npy.h"
#include "encoder/core/residual_blocks.h"

namespace wtex::encoder {

namespace {

// Unit direction at zenith/azimuth (degrees) in the patch frame: the normal
// is +z, azimuth from +x towards +y (as the simulator's texel renderer).
glm::vec3 direction(double zenith_deg, double azimuth_deg) {
  const double t = zenith_deg * std::numbers::pi / 180.0, p = azimuth_deg * std::numbers::pi / 180.0;
  return glm::vec3(static_cast<float>(std::sin(t) * std::cos(p)), static_cast<float>(std::sin(t) * std::sin(p)),
                   static_cast<float>(std::cos(t)));
}

}  // namespace

TexelStream::TexelStream(std::filesystem::path tensor, PolarizerSeparator separator, size_t grid, int m, int threads)
    : tensor_(std::move(tensor)), separator_(std::move(separator)), grid_(grid), m_(m), threads_(threads) {}

template <typename Use>
Status TexelStream::for_each_valid(bool parallel, Use&& use) const {
  auto reader = NpySliceReader::open(tensor_);
  if (!reader.ok()) return reader.error();
  const size_t slices = reader->slices();
  const size_t per_slice = grid_ / slices;  // the grid's first axis is the tensor's (open() checked the shape)
  const size_t pols = separator_.angle_count();
  const size_t texels = static_cast<size_t>(m_) * static_cast<size_t>(m_);
  std::vector<float> slice(reader->slice_elements());
  for (size_t s = 0; s < slices; ++s) {
    WTEX_TRY(reader->read(s, 1, slice.data()));
    auto points = [&](size_t begin, size_t end) {
      std::vector<float> values(pols);
      for (size_t p = begin; p < end; ++p) {
        const float* point = slice.data() + p * pols * texels * 3;
        const uint32_t g = static_cast<uint32_t>(s * per_slice + p);
        for (size_t t = 0; t < texels; ++t) {
          glm::vec3 d, sp;
          bool finite = true;
          for (int c = 0; c < 3 && finite; ++c) {
            for (size_t k = 0; k < pols; ++k) {
              values[k] = point[(k * texels + t) * 3 + static_cast<size_t>(c)];
              finite = finite && std::isfinite(values[k]);
            }
            if (!finite) break;
            const Separated sep = separator_.separate(values.data());
            d[c] = sep.diffuse;
            sp[c] = sep.specular;
          }
          if (finite) use(g, static_cast<uint32_t>(t), d, sp);
        }
      }
    };
    if (parallel) wtex::parallel_for(per_slice, points, threads_);
    else points(0, per_slice);
  }
  return ok_status();
}

Result<std::unique_ptr<TexelStream>> TexelStream::open(const std::filesystem::path& tensor, const CaptureGrid& grid,
                                                       const std::vector<double>& polarizer_deg, int patch_size,
                                                       int threads) {
  auto separator = PolarizerSeparator::make(polarizer_deg);
  if (!separator.ok())
    return make_error(separator.error().code(), tensor.string() + ": " + separator.error().detail());
  auto reader = NpySliceReader::open(tensor);
  if (!reader.ok()) return reader.error();
  const Shape& shape = reader->header().shape;
  const size_t axes = grid.axis_sizes.size();
  Shape want(grid.axis_sizes.begin(), grid.axis_sizes.end());
  want.insert(want.end(), {polarizer_deg.size(), static_cast<size_t>(patch_size), static_cast<size_t>(patch_size), 3});
  if (shape != want || axes == 0)
    return make_error(ErrorCode::InvalidData, tensor.string() + ": shape " + shape_to_string(shape) +
                                                  " is not the session's (axes…, polarizer, m, m, 3) " +
                                                  shape_to_string(want));
  auto stream = std::unique_ptr<TexelStream>(
      new TexelStream(tensor, std::move(separator.value()), grid.size(), patch_size, threads));
  std::atomic<uint64_t> valid{0};
  WTEX_TRY(stream->for_each_valid(true, [&](uint32_t, uint32_t, const glm::vec3&, const glm::vec3&) {
    valid.fetch_add(1, std::memory_order_relaxed);
  }));
  stream->valid_ = valid.load();
  stream->masked_ = static_cast<uint64_t>(grid.size()) * static_cast<uint64_t>(patch_size) * patch_size - stream->valid_;
  return stream;
}

Status TexelStream::visit(size_t, const SampleVisitor& visit) const {
  return for_each_valid(false, [&](uint32_t g, uint32_t t, const glm::vec3& d, const glm::vec3& s) {
    visit(CachedSample{t, g, d, s, true});
  });
}

// The residual build of a texel session, written for its size: every
// texel shares the patch's point and normal (texel_session.h), so the
// model's geometry is computed once per grid point; points are taken in
// chunks so that each texel's run of the chunk's grid points is written
// contiguously into the [x][y][grid] blocks.
Status TexelStream::scatter(const ResidualContext& ctx, size_t face, const ChannelBlocks& blocks,
                            std::vector<uint8_t>& present) const {
  auto reader = NpySliceReader::open(tensor_);
  if (!reader.ok()) return reader.error();
  const size_t slices = reader->slices(), per_slice = grid_ / slices;  // open() checked the shape
  const size_t pols = separator_.angle_count(), m = static_cast<size_t>(m_), texels = m * m;
  const size_t G = grid_;
  const bool residual = ctx.content == BlockContent::Residual;
  const SamplerSetup& su = *ctx.setup;
  const size_t first_texel = face * texels;
  constexpr size_t kChunk = 64;
  std::vector<float> slice(reader->slice_elements());
  for (size_t s = 0; s < slices; ++s) {
    WTEX_TRY(reader->read(s, 1, slice.data()));
    const size_t chunks = (per_slice + kChunk - 1) / kChunk;
    wtex::parallel_for(
        chunks,
        [&](size_t cb, size_t ce) {
          std::vector<ObservationGeometry> geo(kChunk);
          std::vector<float> values(pols);
          for (size_t chunk = cb; chunk < ce; ++chunk) {
            const size_t p0 = chunk * kChunk, p1 = std::min(per_slice, p0 + kChunk);
            const size_t g0 = s * per_slice + p0;
            if (residual)
              for (size_t p = p0; p < p1; ++p)
                observation_geometry(su.geometry->position[first_texel], su.geometry->normal[first_texel],
                                     su.view_centres[g0 + p - p0], su.lights[g0 + p - p0], nullptr, ctx.lobe.model,
                                     ctx.lobe.eta, geo[p - p0]);
            for (size_t t = 0; t < texels; ++t) {
              const glm::vec3 kd = residual ? (*ctx.albedo)[first_texel + t] : glm::vec3(0.0f);
              const size_t row = ((t % m) * m + t / m) * G + g0;  // [x][y] of texel t = y·m + x
              for (size_t p = p0; p < p1; ++p) {
                const float* point = slice.data() + p * pols * texels * 3;
                glm::vec3 v(0.0f);
                bool finite = true;
                for (int c = 0; c < 3 && finite; ++c) {
                  for (size_t k = 0; k < pols; ++k) {
                    values[k] = point[(k * texels + t) * 3 + static_cast<size_t>(c)];
                    finite = finite && std::isfinite(values[k]);
                  }
                  const Separated sep = separator_.separate(values.data());
                  v[c] = sep.diffuse + sep.specular;
                }
                if (!finite) continue;  // masked: filled later like an unseen sample
                if (residual) v -= evaluate_reflection(kd, ctx.lobe, geo[p - p0]);
                const size_t o = row + (p - p0);
                for (int c = 0; c < 3; ++c)
                  if (blocks[c]) (*blocks[c])[o] = v[c];
                present[o] = 1;
              }
            }
          }
        },
        threads_);
  }
  return ok_status();
}

Result<TexelPoint> texel_point(const Session& session, const std::vector<double>& values, const std::string& what) {
  double light_az = 0, light_zen = 0, view_az = 0, view_zen = 0;  // an axis the session lacks is 0°
  for (size_t a = 0; a < session.axes.size(); ++a) {
    const std::string& n = session.axes[a].name;
    double* slot = n == "light_azimuth" ? &light_az : n == "light_zenith" ? &light_zen : n == "view_azimuth" ? &view_az
                   : n == "view_zenith" ? &view_zen : nullptr;
    if (!slot)
      return make_error(ErrorCode::InvalidData, what + ": texel-session axis '" + n +
                                                    "' is not one of light_azimuth, light_zenith, view_azimuth, "
                                                    "view_zenith");
    *slot = values[a];
  }
  TexelPoint p;
  p.view_centre = direction(view_zen, view_az);
  p.light.position = direction(light_zen, light_az);
  p.light.intensity = session.lights.empty() ? glm::vec3(1.0f) : glm::vec3(session.lights[0].intensity);
  return p;
}

Status fill_texel_views(const Session& session, const CaptureGrid& grid, const std::string& what,
                        SamplerSetup& setup) {
  setup.view_centres.assign(grid.size(), glm::vec3(0.0f));
  setup.lights.assign(grid.size(), {});
  std::vector<double> values(session.axes.size(), 0.0);
  for (size_t g = 0; g < grid.size(); ++g) {
    // Row-major axis indices of grid point g (last axis fastest).
    size_t rem = g;
    for (size_t a = values.size(); a-- > 0;) {
      values[a] = session.axes[a].values[rem % grid.axis_sizes[a]];  // axis sizes >= 1 (session validation)
      rem /= grid.axis_sizes[a];
    }
    auto p = texel_point(session, values, what);
    if (!p.ok()) return p.error();
    setup.view_centres[g] = p->view_centre;
    setup.lights[g] = {p->light};
  }
  return ok_status();
}

}  // namespace wtex::encoder
