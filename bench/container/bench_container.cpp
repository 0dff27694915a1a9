// Cost of writing and of fully validating a paper-sized container: 4,096
// faces of 16x16 texels, 36 turntable views, 3 channels (12,288 blocks of
// 9,216 coefficients), with 2% of the coefficients kept (184 entries per
// block, 2.26 M entries, 18 MB of entries). Counters report MB/s of container
// bytes and million entries per second (Mentry/s). The reader's figure
// includes every check of docs/container.md, all checksums included.
#include <benchmark/benchmark.h>

#include <cmath>
#include <random>

#include "common/container/checksum.h"
#include "common/container/container_reader.h"
#include "common/container/container_writer.h"

namespace wc = wtex::container;

namespace {

constexpr uint32_t kFaces = 4096;
constexpr uint32_t kPatch = 16;
constexpr uint32_t kViews = 36;
constexpr uint32_t kChannels = 3;
constexpr uint32_t kEntriesPerBlock = 184;  // 2% of 16 * 16 * 36

wc::ContainerContents make_contents() {
  wc::ContainerContents c;
  c.metadata.method = "wavelet-texture";
  wc::SamplingAxis views{"turntable", "deg", true, {}};
  for (uint32_t v = 0; v < kViews; ++v) views.values.push_back(10.0 * v);
  c.metadata.sampling_axes = {views};

  // A strip of independent triangles: 3 vertices per face.
  c.mesh.vertex_count = kFaces * 3;
  for (uint32_t f = 0; f < kFaces; ++f) {
    float x = static_cast<float>(f);
    c.mesh.positions.insert(c.mesh.positions.end(), {x, 0, 0, x + 1, 0, 0, x, 1, 0});
    c.mesh.normals.insert(c.mesh.normals.end(), {0, 0, 1, 0, 0, 1, 0, 0, 1});
    c.mesh.indices.insert(c.mesh.indices.end(), {3 * f, 3 * f + 1, 3 * f + 2});
  }
  const uint32_t per_row = 1024 / kPatch;
  c.atlas.patch_size = kPatch;
  c.atlas.width = 1024;
  c.atlas.height = 1024;
  for (uint32_t f = 0; f < kFaces; ++f) {
    c.atlas.origins.push_back({(f % per_row) * kPatch, (f / per_row) * kPatch});
    c.atlas.face_flags.push_back(0);
  }
  wc::DiffuseParams d;
  d.codec = wc::DiffuseCodec::UInt8Scaled;
  d.width = d.height = 1024;
  d.channels = kChannels;
  d.scale = 1.f / 255.f;
  d.quantized.assign(1024 * 1024 * kChannels, 128);
  c.diffuse = d;
  wc::SpecularParams s;
  s.model = wc::SpecularModel::SimplifiedTorranceSparrow;
  s.codec = wc::SpecularCodec::Paper;
  s.ks_quantized = {200, 190, 180, 0};
  s.ks_scale = 1.f / 255.f;
  s.sigma = 0.1f;
  c.specular = s;

  wc::CoefficientSet k;
  k.encoding = wc::EntryEncoding::QuantizedInt32;
  k.channels = kChannels;
  k.axes = {{kPatch, kPatch, 3, wc::WaveletId::Db2, false, wc::PaddingMode::None},
            {kPatch, kPatch, 3, wc::WaveletId::Db2, false, wc::PaddingMode::None},
            {kViews, kViews, 2, wc::WaveletId::Db2, true, wc::PaddingMode::None}};
  auto layout = wc::make_index_layout(k.axes).value();
  std::mt19937 rng(5);
  const uint32_t cells = kPatch * kPatch * kViews;
  for (uint32_t f = 0; f < kFaces; ++f) {
    for (uint32_t ch = 0; ch < kChannels; ++ch) {
      wc::CoefficientBlock b;
      b.face = f;
      b.channel = ch;
      b.scale = 1e-4f;
      uint32_t start = rng() % cells;
      for (uint32_t e = 0; e < kEntriesPerBlock; ++e) {
        uint32_t flat = (start + e * 37) % cells;  // 37 is coprime to 9216: distinct positions
        b.indices.push_back(wc::pack_index(layout, flat % kPatch, (flat / kPatch) % kPatch, flat / (kPatch * kPatch)));
        b.quantized.push_back(static_cast<int32_t>(rng() % 200000) - 100000);
      }
      k.blocks.push_back(std::move(b));
    }
  }
  c.coefficients = std::move(k);
  return c;
}

const wc::ContainerContents& contents() {
  static const wc::ContainerContents c = make_contents();
  return c;
}

const std::vector<uint8_t>& file_bytes() {
  static const std::vector<uint8_t> bytes = wc::make_writer(contents())->build().value();
  return bytes;
}

void set_counters(benchmark::State& state, uint64_t bytes, bool per_entry = true) {
  const double entries = double(kFaces) * kChannels * kEntriesPerBlock;
  state.counters["MB/s"] = benchmark::Counter(double(bytes) * state.iterations() / 1e6, benchmark::Counter::kIsRate);
  if (per_entry)
    state.counters["Mentry/s"] = benchmark::Counter(entries * state.iterations() / 1e6, benchmark::Counter::kIsRate);
  state.counters["file_MB"] = double(bytes) / 1e6;
}

// Serializing every section (sorting entries, validating) and laying out the file in memory.
void BM_BuildContainer(benchmark::State& state) {
  for (auto _ : state) {
    auto w = wc::make_writer(contents());
    auto bytes = w->build();
    if (!bytes.ok()) state.SkipWithError(bytes.error().message().c_str());
    benchmark::DoNotOptimize(bytes->data());
  }
  set_counters(state, file_bytes().size());
}
BENCHMARK(BM_BuildContainer)->Unit(benchmark::kMillisecond);

// The reader on a memory buffer: structure, checksums, every section, every entry.
void BM_ParseContainer(benchmark::State& state) {
  const auto& bytes = file_bytes();
  for (auto _ : state) {
    auto v = wc::parse_container(bytes, "bench.wtex");
    if (!v.ok()) state.SkipWithError(v.error().message().c_str());
    benchmark::DoNotOptimize(v->coefficients->entry_count());
  }
  set_counters(state, bytes.size());
}
BENCHMARK(BM_ParseContainer)->Unit(benchmark::kMillisecond);

// The same without payload checksums, to show what the checksums cost.
void BM_ParseContainerNoChecksums(benchmark::State& state) {
  const auto& bytes = file_bytes();
  for (auto _ : state) {
    auto v = wc::parse_container(bytes, "bench.wtex", {wc::ChecksumPolicy::Skip});
    if (!v.ok()) state.SkipWithError(v.error().message().c_str());
    benchmark::DoNotOptimize(v->coefficients->entry_count());
  }
  set_counters(state, bytes.size());
}
BENCHMARK(BM_ParseContainerNoChecksums)->Unit(benchmark::kMillisecond);

void BM_Checksum(benchmark::State& state) {
  const auto& bytes = file_bytes();
  for (auto _ : state) benchmark::DoNotOptimize(wc::checksum64(bytes));
  set_counters(state, bytes.size(), /*per_entry=*/false);
}
BENCHMARK(BM_Checksum)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
