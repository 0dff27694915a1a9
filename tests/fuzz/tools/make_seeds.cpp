// Writes the generated part of the fuzz seed corpora into
// tests/fuzz/corpus/<target>/seed-*: small valid inputs of every kind each
// reader accepts, so that the fuzzers start from deep inside the formats.
// The bundled assets (assets/scenes, assets/meshes, assets/demo) are passed
// to the fuzzers as extra seed folders by scripts/fuzz and are not copied.
// Run once after a format change: build/fuzz/bin/fuzz_make_seeds tests/fuzz/corpus
#include <ImfChannelList.h>
#include <ImfFrameBuffer.h>
#include <ImfHeader.h>
#include <ImfOutputFile.h>
#include <ImfTiledOutputFile.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "common/container/container_writer.h"
#include "common/core/atomic_file.h"
#include "common/image/exr_io.h"
#include "common/image/png_io.h"
#include "common/mesh/gltf_io.h"
#include "common/tensor/npy.h"
#include "tests/common/container/sample_container.h"
#include "tests/fuzz/targets/gltf_template.h"
#include "tests/fuzz/targets/session_template.h"

namespace fs = std::filesystem;

namespace {

bool failed = false;

void put(const fs::path& path, const std::string& bytes) {
  fs::create_directories(path.parent_path());
  std::ofstream(path, std::ios::binary) << bytes;
  std::printf("%s (%zu bytes)\n", path.c_str(), bytes.size());
}

std::string slurp(const fs::path& path) {
  auto r = wtex::read_file(path, 1 << 26);
  if (!r.ok()) {
    std::fprintf(stderr, "%s\n", r.error().message().c_str());
    failed = true;
    return {};
  }
  return *r;
}

wtex::ImageF pattern(int w, int h, int c) {
  wtex::ImageF img(w, h, c);
  for (size_t i = 0; i < img.data.size(); ++i) img.data[i] = static_cast<float>(i % 7) / 7.0f;
  return img;
}

// OpenEXR directly, for compressions and layouts our writer does not use.
void exr_with(const fs::path& path, Imf::Compression compression, bool tiled, Imf::PixelType type) {
  const int w = 5, h = 3;
  std::vector<float> f(static_cast<size_t>(w * h * 3), 0.25f);
  std::vector<uint32_t> u(static_cast<size_t>(w * h * 3), 7);
  Imf::Header header(w, h);
  header.compression() = compression;
  for (const char* c : {"R", "G", "B"}) header.channels().insert(c, Imf::Channel(type));
  if (tiled) header.setTileDescription(Imf::TileDescription(4, 2, Imf::ONE_LEVEL));
  Imf::FrameBuffer fb;
  char* base = type == Imf::UINT ? reinterpret_cast<char*>(u.data()) : reinterpret_cast<char*>(f.data());
  for (int c = 0; c < 3; ++c)
    fb.insert(c == 0 ? "R" : c == 1 ? "G" : "B",
              Imf::Slice(type == Imf::UINT ? Imf::UINT : Imf::FLOAT, base + 4 * c, 12, 12 * w));
  if (tiled) {
    Imf::TiledOutputFile out(path.c_str(), header);
    out.setFrameBuffer(fb);
    out.writeTiles(0, out.numXTiles() - 1, 0, out.numYTiles() - 1);
  } else {
    Imf::OutputFile out(path.c_str(), header);
    out.setFrameBuffer(fb);
    out.writePixels(h);
  }
  std::printf("%s\n", path.c_str());
}

// Sessions over grids of 2 and 3 axes built from the template's session.json
// (its 8 exposures reused), and one input per grid error that
// validate_session must name (missing tuple, duplicate tuple, a one-valued
// axis, too many axes, more than 2^32 grid points).
void grid_session_seeds(const fs::path& out, const std::string& template_json) {
  using nlohmann::json;
  const json base = json::parse(template_json);
  auto axis = [](const std::string& name, std::vector<double> values, bool periodic, const char* unit) {
    return json{{"name", name}, {"values", values}, {"periodic", periodic}, {"unit", unit}};
  };
  // turntable_deg (2 views) x light_index (2 lamps); grid point (v, k) reuses
  // the template's exposures of its view 2v + k.
  json two = base;
  two["camera"]["turntable"]["angles_deg"] = {0, 180};
  two["lights"] = {base["lights"][0], base["lights"][0]};
  two["lights"][1]["position"] = {-0.5, -1.0, 0.0};
  two["axes"] = {axis("turntable_deg", {0, 180}, true, "deg"), axis("light_index", {0, 1}, false, "index")};
  for (json& e : two["images"]) {
    const int t = e["view"].get<int>();
    e["indices"] = {t / 2, t % 2};
    e["view"] = t / 2;
    e["lights"] = {t % 2};
  }
  put(out / "seed-image-2axis-session.json", two.dump() + "\n");
  // turntable_deg x light_azimuth x light_zenith, 2 x 2 x 2, four lamps.
  json three = two;
  three["lights"] = {two["lights"][0], two["lights"][1], two["lights"][0], two["lights"][1]};
  three["lights"][2]["position"] = {0.5, -2.0, 0.0};
  three["lights"][3]["position"] = {-0.5, -2.0, 0.0};
  three["axes"] = {axis("turntable_deg", {0, 180}, true, "deg"), axis("light_azimuth", {0, 180}, true, "deg"),
                   axis("light_zenith", {30, 60}, false, "deg")};
  three["images"] = json::array();
  for (int z = 0; z < 2; ++z)
    for (json e : two["images"]) {
      const int v = e["indices"][0].get<int>(), a = e["indices"][1].get<int>();
      e["indices"] = {v, a, z};
      e["lights"] = {2 * z + a};
      three["images"].push_back(e);
    }
  put(out / "seed-image-3axis-session.json", three.dump() + "\n");

  json missing = two;
  missing["images"].erase(3);
  missing["images"].erase(2);
  put(out / "seed-grid-missing-tuple.json", missing.dump() + "\n");
  json duplicate = two;
  duplicate["images"][3]["indices"] = {0, 0};
  duplicate["images"][3]["lights"] = {0};
  duplicate["images"][3]["exposure"] = duplicate["images"][1]["exposure"];  // else it is bracketing
  put(out / "seed-grid-duplicate-tuple.json", duplicate.dump() + "\n");
  json one_value = two;
  one_value["axes"][1]["values"] = {0};
  for (json& e : one_value["images"]) e["indices"][1] = 0;
  put(out / "seed-grid-one-valued-axis.json", one_value.dump() + "\n");
  json many = two;
  for (int a = 2; a < 7; ++a) {
    many["axes"].push_back(axis("extra_" + std::to_string(a), {0, 1}, false, "index"));
    for (json& e : many["images"]) e["indices"].push_back(0);
  }
  put(out / "seed-grid-too-many-axes.json", many.dump() + "\n");
  json huge = two;
  std::vector<double> wide(2048);
  for (size_t i = 0; i < wide.size(); ++i) wide[i] = static_cast<double>(i);
  for (const char* name : {"u", "v", "w"}) {
    huge["axes"].push_back(axis(name, wide, false, "index"));
    for (json& e : huge["images"]) e["indices"].push_back(0);
  }
  put(out / "seed-grid-beyond-32-bits.json", huge.dump() + "\n");
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: fuzz_make_seeds CORPUS_ROOT (tests/fuzz/corpus)\n");
    return 2;
  }
  const fs::path root = argv[1];

  // container: every section, both coefficient storages.
  for (auto [storage, name] : {std::pair{wtex_test::Storage::Float, "float"}, {wtex_test::Storage::Paper, "paper"}}) {
    const auto bytes = wtex_test::build_bytes(wtex_test::make_sample_contents(storage));
    put(root / "container" / ("seed-sample-" + std::string(name) + ".wtex"), std::string(bytes.begin(), bytes.end()));
  }
  // An atlas of mixed patch sides (atlas payload major 2).
  const auto mixed = wtex_test::build_bytes(wtex_test::make_mixed_sample_contents());
  put(root / "container" / "seed-sample-mixed.wtex", std::string(mixed.begin(), mixed.end()));
  // Compact storage's coded atlas (payload major 3) and coded metadata (major 2).
  wtex::container::ContainerContents coded = wtex_test::make_mixed_sample_contents();
  coded.atlas.coded = true;
  coded.metadata.coded = true;
  const auto coded_bytes = wtex_test::build_bytes(coded);
  put(root / "container" / "seed-sample-coded.wtex", std::string(coded_bytes.begin(), coded_bytes.end()));
  // Compact storage's context-coded coefficients (entry encoding 3).
  wtex::container::ContainerContents context = wtex_test::make_sample_contents(wtex_test::Storage::Paper);
  context.coefficients->encoding = wtex::container::EntryEncoding::ContextCoded;
  const auto context_bytes = wtex_test::build_bytes(context);
  put(root / "container" / "seed-sample-context-coded.wtex", std::string(context_bytes.begin(), context_bytes.end()));

  // npy: both dtypes, ranks 0..3, an empty extent, a version 2.0 header.
  const fs::path tmp = fs::temp_directory_path() / ("wtex_make_seeds_" + std::to_string(::getpid()));
  fs::create_directories(tmp);
  auto npy = [&](const std::string& name, auto tensor) {
    if (!wtex::write_npy(tmp / name, tensor).ok()) failed = true;
    put(root / "npy" / ("seed-" + name), slurp(tmp / name));
  };
  npy("f4-rank3.npy", wtex::Tensor<float>(wtex::Shape{2, 3, 2}, std::vector<float>(12, 0.5f)));
  npy("f8-rank0.npy", wtex::Tensor<double>(wtex::Shape{}, std::vector<double>(1, 2.0)));
  npy("f4-empty.npy", wtex::Tensor<float>(wtex::Shape{0, 4}, std::vector<float>()));
  {
    auto header = wtex::encode_npy_header(wtex::DType::Float64, wtex::Shape{3}, 2);
    std::string bytes = *header + std::string(24, '\0');
    put(root / "npy" / "seed-f8-v2.npy", bytes);
  }

  // png: 8 and 16 bit, 1..4 channels, both transfer functions.
  for (int c = 1; c <= 4; ++c)
    for (int bits : {8, 16}) {
      auto png = wtex::encode_png(pattern(3, 2, c), bits, c % 2 ? wtex::TransferFunction::Srgb : wtex::TransferFunction::Linear, "seed");
      if (!png.ok()) failed = true;
      else put(root / "png" / ("seed-c" + std::to_string(c) + "-" + std::to_string(bits) + ".png"), *png);
    }

  // exr: our writer (1..4 channels, none/zip), OpenEXR's other compressions,
  // a tiled file, UINT channels.
  for (int c = 1; c <= 4; ++c)
    for (auto comp : {wtex::ExrCompression::None, wtex::ExrCompression::Zip}) {
      const std::string name = "seed-c" + std::to_string(c) + (comp == wtex::ExrCompression::Zip ? "-zip" : "-none") + ".exr";
      if (!wtex::write_exr(pattern(4, 3, c), root / "exr" / name, comp).ok()) failed = true;
      std::printf("%s\n", (root / "exr" / name).c_str());
    }
  try {
    exr_with(root / "exr" / "seed-rle.exr", Imf::RLE_COMPRESSION, false, Imf::FLOAT);
    exr_with(root / "exr" / "seed-piz.exr", Imf::PIZ_COMPRESSION, false, Imf::FLOAT);
    exr_with(root / "exr" / "seed-zips.exr", Imf::ZIPS_COMPRESSION, false, Imf::FLOAT);
    exr_with(root / "exr" / "seed-b44.exr", Imf::B44_COMPRESSION, false, Imf::FLOAT);
    exr_with(root / "exr" / "seed-tiled.exr", Imf::ZIP_COMPRESSION, true, Imf::FLOAT);
    exr_with(root / "exr" / "seed-uint.exr", Imf::NO_COMPRESSION, false, Imf::UINT);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "OpenEXR: %s\n", e.what());
    failed = true;
  }

  // session: the template's session.json, and a texel-kind one for the
  // template's texels.npy.
  {
    const fs::path dir = tmp / "session";
    if (!wtex_fuzz::write_template_session(dir)) failed = true;
    put(root / "session" / "seed-image-session.json", slurp(dir / "session.json"));
    put(root / "session" / "seed-texel-session.json",
        R"({"schema": {"name": "wavetex-session", "version": 1}, "kind": "texel", "lights": [],)"
        R"( "axes": [{"name": "light_azimuth", "values": [0, 90, 180, 270], "periodic": true, "unit": "deg"}],)"
        R"( "texel": {"file": "texels.npy", "dtype": "<f4", "shape": [4, 2, 4, 4, 3], "polarizer_deg": [0, 90]}})"
        "\n");
    put(root / "session" / "seed-texel-3axis-session.json",
        R"({"schema": {"name": "wavetex-session", "version": 1}, "kind": "texel", "lights": [],)"
        R"( "axes": [{"name": "light_azimuth", "values": [0, 180], "periodic": true, "unit": "deg"},)"
        R"( {"name": "light_zenith", "values": [30, 60], "periodic": false, "unit": "deg"},)"
        R"( {"name": "view_zenith", "values": [10, 40], "periodic": false, "unit": "deg"}],)"
        R"( "texel": {"file": "texels_3axis.npy", "dtype": "<f4", "shape": [2, 2, 2, 2, 4, 4, 3],)"
        R"( "polarizer_deg": [0, 90]}})"
        "\n");
    grid_session_seeds(root / "session", slurp(dir / "session.json"));
  }

  // gltf: external buffer with and without texture, an escaping URI (must
  // be refused), a self-contained file from our writer, and a GLB.
  put(root / "gltf" / "seed-external.gltf", wtex_fuzz::tetrahedron_gltf("buffer.bin", false));
  put(root / "gltf" / "seed-textured.gltf", wtex_fuzz::tetrahedron_gltf("buffer.bin", true));
  put(root / "gltf" / "seed-escape.gltf", wtex_fuzz::tetrahedron_gltf("../outside.bin", false));
  {
    wtex::Mesh m;
    m.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
    m.indices = {0, 2, 1, 0, 1, 3, 0, 3, 2, 1, 2, 3};
    m.normals = wtex::compute_area_weighted_normals(m.positions, m.indices);
    m.texcoords = {{0, 0}, {1, 0}, {0, 1}, {1, 1}};
    m.base_color = wtex::ImageF(2, 2, 3, 0.5f);
    if (!wtex::write_gltf(m, tmp / "embedded.gltf").ok()) failed = true;
    put(root / "gltf" / "seed-embedded.gltf", slurp(tmp / "embedded.gltf"));
  }
  {
    // GLB: 12-byte header, a JSON chunk and a BIN chunk, each 4-byte aligned.
    std::string json = wtex_fuzz::tetrahedron_gltf("", false);
    json.replace(json.find(R"("uri":"",)"), 9, "");
    while (json.size() % 4) json += ' ';
    const std::string bin = wtex_fuzz::tetrahedron_buffer(false);
    auto u32 = [](uint32_t v) { return std::string(reinterpret_cast<const char*>(&v), 4); };
    const uint32_t total = static_cast<uint32_t>(12 + 8 + json.size() + 8 + bin.size());
    put(root / "gltf" / "seed-binary.glb", std::string("glTF") + u32(2) + u32(total) + u32(static_cast<uint32_t>(json.size())) +
                                               "JSON" + json + u32(static_cast<uint32_t>(bin.size())) + std::string("BIN\0", 4) + bin);
  }

  std::error_code ec;
  fs::remove_all(tmp, ec);
  return failed ? 1 : 0;
}
