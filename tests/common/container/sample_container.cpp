#include "sample_container.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include "common/container/checksum.h"

namespace wtex_test {

wc::ContainerContents make_sample_contents(Storage storage) {
  wc::ContainerContents c;
  c.metadata.method = "wavelet-texture";
  wc::SamplingAxis turntable{"turntable", "deg", true, {}};
  for (int i = 0; i < 8; ++i) turntable.values.push_back(45.0 * i);
  wc::SamplingAxis light{"light_zenith", "deg", false, {0, 12.5, 25, 37.5, 50, 62.5}};
  c.metadata.sampling_axes = {turntable, light};
  c.metadata.encoder = {{"storage", storage == Storage::Float ? "float" : "paper"}, {"budget", 0.25}};
  c.metadata.provenance = {{"tool", "container tests"}};
  c.metadata.extra = {{"future_key", {1, 2, 3}}};

  c.mesh.vertex_count = 6;
  c.mesh.positions = {0, 0, 0, 1, 0, 0, 0, 1, 0, 1, 1, 0, 0, 0, 1, 1, 0, 1};
  c.mesh.normals = {0, 0, 1, 0, 0, 1, 0, 0, 1, 0, 0, 1, 0.6f, 0, 0.8f, 0.6f, 0, 0.8f};
  c.mesh.indices = {0, 1, 2, 2, 1, 3, 0, 4, 1, 1, 4, 5};
  for (int i = 0; i < 4 * 6; ++i) c.mesh.corner_uvs.push_back(0.05f * i);

  c.atlas.patch_size = 4;
  c.atlas.width = 8;
  c.atlas.height = 8;
  c.atlas.origins = {{0, 0}, {4, 0}, {0, 4}, {4, 4}};
  c.atlas.face_flags = {0, wc::kFaceUnobserved, 0, 0};

  wc::DiffuseParams d;
  d.width = 8;
  d.height = 8;
  d.channels = 3;
  if (storage == Storage::Float) {
    d.codec = wc::DiffuseCodec::Float32;
    for (int i = 0; i < 8 * 8 * 3; ++i) d.albedo.push_back(0.004f * i);
  } else {
    d.codec = wc::DiffuseCodec::UInt8Scaled;
    d.scale = 1.f / 255.f;
    for (int i = 0; i < 8 * 8 * 3; ++i) d.quantized.push_back(static_cast<uint8_t>(i));
  }
  c.diffuse = d;

  wc::SpecularParams s;
  s.model = wc::SpecularModel::SimplifiedTorranceSparrow;
  s.channels = 3;
  s.sigma = 0.21f;
  if (storage == Storage::Float) {
    s.codec = wc::SpecularCodec::Float32;
    s.ks = {0.5f, 0.4f, 0.3f, 0.f};
  } else {
    s.codec = wc::SpecularCodec::Paper;
    s.ks_quantized = {128, 100, 77, 0};
    s.ks_scale = 1.f / 255.f;
  }
  c.specular = s;

  wc::CoefficientSet k;
  k.encoding = storage == Storage::Float ? wc::EntryEncoding::Float32 : wc::EntryEncoding::QuantizedInt32;
  k.channels = 3;
  k.axes = {{4, 4, 2, wc::WaveletId::Db2, false, wc::PaddingMode::None},
            {4, 4, 2, wc::WaveletId::Db2, false, wc::PaddingMode::None},
            {8, 8, 3, wc::WaveletId::Db2, true, wc::PaddingMode::None},
            {8, 6, 2, wc::WaveletId::Db2, false, wc::PaddingMode::Smooth}};
  auto layout = wc::make_index_layout(k.axes);
  EXPECT_TRUE(layout.ok());
  std::mt19937 rng(1234);
  for (uint32_t f = 0; f < 4; ++f) {
    for (uint32_t ch = 0; ch < 3; ++ch) {
      if (f == 2 && ch == 1) continue;  // a block with no entries at all is legal: it is simply absent
      wc::CoefficientBlock b;
      b.face = f;
      b.channel = ch;
      b.scale = storage == Storage::Float ? 1.f : 1e-3f * (1 + f);
      const uint32_t n = 5 + f * 3 + ch;
      for (uint32_t e = 0; e < n; ++e) {
        // Distinct positions: walk the tensor with a stride coprime to its size (1024).
        uint32_t flat = (e * 97 + f * 13 + ch * 5) % 1024;
        uint32_t x = flat % 4, y = (flat / 4) % 4, sample = flat / 16;
        b.indices.push_back(wc::pack_index(*layout, x, y, sample));
        float v = std::uniform_real_distribution<float>(-2.f, 2.f)(rng);
        if (storage == Storage::Float) b.values.push_back(v);
        else b.quantized.push_back(static_cast<int32_t>(v * 1000.f));
      }
      k.blocks.push_back(std::move(b));
    }
  }
  c.coefficients = std::move(k);
  return c;
}

wc::ContainerContents make_mixed_sample_contents() {
  wc::ContainerContents c = make_sample_contents();
  auto atlas = wc::atlas_with_sides(c.atlas, {4, 2, 2, 4});
  EXPECT_TRUE(atlas.ok()) << atlas.error().message();
  c.atlas = *atlas;
  c.atlas.origins = {{0, 0}, {4, 0}, {6, 0}, {4, 4}};
  auto layout = wc::make_index_layout(c.coefficients->axes).value();
  for (wc::CoefficientBlock& b : c.coefficients->blocks) {
    if (c.atlas.side(b.face) == 4) continue;
    std::vector<uint32_t> kept;
    std::vector<float> values;
    for (size_t e = 0; e < b.indices.size(); ++e) {
      const wc::UnpackedIndex u = wc::unpack_index(layout, b.indices[e]);
      const uint32_t moved = wc::pack_index(layout, u.x % 2, u.y % 2, u.sample);
      if (std::find(kept.begin(), kept.end(), moved) != kept.end()) continue;  // the writer refuses duplicates
      kept.push_back(moved);
      values.push_back(b.values[e]);
    }
    b.indices = kept;
    b.values = values;
  }
  return c;
}

std::vector<uint8_t> build_bytes(const wc::ContainerContents& contents) {
  auto w = wc::make_writer(contents);
  EXPECT_TRUE(w.ok()) << (w.ok() ? "" : w.error().message());
  auto bytes = w->build();
  EXPECT_TRUE(bytes.ok());
  return *bytes;
}

std::vector<uint8_t> section_payload(const wc::ContainerContents& c, wc::SectionType type) {
  wtex::Result<std::vector<uint8_t>> r = std::vector<uint8_t>{};
  switch (type) {
    case wc::SectionType::Metadata: r = wc::serialize_metadata(c.metadata); break;
    case wc::SectionType::Mesh: r = wc::serialize_mesh(c.mesh); break;
    case wc::SectionType::AtlasLayout: r = wc::serialize_atlas(c.atlas); break;
    case wc::SectionType::Diffuse: r = wc::serialize_diffuse(*c.diffuse); break;
    case wc::SectionType::Specular: r = wc::serialize_specular(*c.specular); break;
    case wc::SectionType::Coefficients: r = wc::serialize_coefficients(*c.coefficients); break;
    case wc::SectionType::EigenTexture: r = wc::serialize_eigen_texture(*c.eigen_texture); break;
    case wc::SectionType::Jpeg2000: r = wc::serialize_jpeg2000(*c.jpeg2000); break;
  }
  EXPECT_TRUE(r.ok()) << (r.ok() ? "" : r.error().message());
  return *r;
}

std::vector<uint8_t> build_with_patched_payload(const wc::ContainerContents& c, wc::SectionType type,
                                                const std::function<void(std::vector<uint8_t>&)>& patch) {
  wc::ContainerWriter w;
  for (wc::SectionType t : {wc::SectionType::Metadata, wc::SectionType::Mesh, wc::SectionType::AtlasLayout,
                            wc::SectionType::Diffuse, wc::SectionType::Specular, wc::SectionType::Coefficients}) {
    std::vector<uint8_t> payload = section_payload(c, t);
    if (t == type) patch(payload);
    const uint16_t major = t == wc::SectionType::AtlasLayout ? wc::atlas_payload_major(c.atlas)
                           : t == wc::SectionType::Metadata  ? wc::metadata_payload_major(c.metadata)
                                                             : 1;
    w.add_raw(wc::RawSection{static_cast<uint32_t>(t), major, 0, 0, std::move(payload)});
  }
  auto bytes = w.build();
  EXPECT_TRUE(bytes.ok());
  return *bytes;
}

uint64_t record_offset(const std::vector<uint8_t>& file, size_t i) {
  auto h = get<wc::FileHeader>(file, 0);
  return h.section_table_offset + i * h.section_record_size;
}

size_t section_index(const std::vector<uint8_t>& file, wc::SectionType type) {
  auto h = get<wc::FileHeader>(file, 0);
  for (size_t i = 0; i < h.section_count; ++i)
    if (get<wc::SectionRecord>(file, record_offset(file, i)).type == static_cast<uint32_t>(type)) return i;
  ADD_FAILURE() << "no section of type " << static_cast<uint32_t>(type);
  return 0;
}

void reseal(std::vector<uint8_t>& file) {
  auto h = get<wc::FileHeader>(file, 0);
  uint64_t table_bytes = uint64_t{h.section_count} * h.section_record_size;
  if (h.section_table_offset + table_bytes <= file.size())
    h.table_checksum = wc::checksum64(std::span(file).subspan(h.section_table_offset, table_bytes));
  h.header_checksum = 0;
  put(file, 0, h);
  h.header_checksum = wc::checksum64(std::span(file).subspan(0, sizeof(wc::FileHeader)));
  put(file, 0, h);
}

std::filesystem::path scratch_dir(const std::string& name) {
  auto d = std::filesystem::temp_directory_path() / ("wtex_container_test_" + name);
  std::filesystem::remove_all(d);
  std::filesystem::create_directories(d);
  return d;
}

}  // namespace wtex_test
