// Every named reader error, each produced by a crafted file. Each message must
// name the file (and the section, where there is one).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "common/container/container_reader.h"
#include "common/container/limits.h"
#include "sample_container.h"

namespace wc = wtex::container;
using wtex::ErrorCode;
using wtex_test::get;
using wtex_test::put;
using wtex_test::reseal;

namespace {

const char* const kName = "crafted.wtex";

void expect_error(const std::vector<uint8_t>& bytes, ErrorCode code, const std::string& must_contain) {
  auto r = wc::parse_container(bytes, kName);
  ASSERT_FALSE(r.ok()) << "expected " << wtex::error_code_name(code) << " containing '" << must_contain << "'";
  EXPECT_EQ(r.error().code(), code) << r.error().message();
  EXPECT_NE(r.error().message().find(kName), std::string::npos) << r.error().message();
  EXPECT_NE(r.error().message().find(must_contain), std::string::npos) << r.error().message();
}

std::vector<uint8_t> good() { return wtex_test::build_bytes(wtex_test::make_sample_contents()); }

wc::SectionRecord record(const std::vector<uint8_t>& b, wc::SectionType t) {
  return get<wc::SectionRecord>(b, wtex_test::record_offset(b, wtex_test::section_index(b, t)));
}
void set_record(std::vector<uint8_t>& b, wc::SectionType t, const wc::SectionRecord& r) {
  put(b, wtex_test::record_offset(b, wtex_test::section_index(b, t)), r);
}

std::vector<uint8_t> patched(wc::SectionType t, const std::function<void(std::vector<uint8_t>&)>& patch) {
  return wtex_test::build_with_patched_payload(wtex_test::make_sample_contents(), t, patch);
}

}  // namespace

TEST(ContainerReaderErrors, GoodFileParses) {
  auto r = wc::parse_container(good(), kName);
  ASSERT_TRUE(r.ok()) << r.error().message();
}

TEST(ContainerReaderErrors, BadMagic) {
  auto b = good();
  b[1] = 'X';
  expect_error(b, ErrorCode::BadMagic, "magic");
  std::string text = "{\"this is\": \"json, not a container\"}";
  expect_error(std::vector<uint8_t>(text.begin(), text.end()), ErrorCode::BadMagic, "magic");
}

TEST(ContainerReaderErrors, TruncatedHeader) {
  auto b = good();
  b.resize(40);
  expect_error(b, ErrorCode::Truncated, "header");
  b.resize(5);  // a prefix of the magic
  expect_error(b, ErrorCode::Truncated, "header");
  expect_error({}, ErrorCode::Truncated, "empty");
}

TEST(ContainerReaderErrors, TruncatedSectionTable) {
  auto b = good();
  b.resize(64 + 48 * 2 + 20);  // mid-way through the third record
  auto h = get<wc::FileHeader>(b, 0);
  h.file_size = b.size();  // a consistent header: only the table is short
  put(b, 0, h);
  reseal(b);
  expect_error(b, ErrorCode::Truncated, "section table");
}

TEST(ContainerReaderErrors, TruncatedFile) {
  auto b = good();
  b.resize(b.size() - 1);
  expect_error(b, ErrorCode::Truncated, "declares");
}

TEST(ContainerReaderErrors, SectionPastEndOfFileIsOutOfBounds) {
  auto b = good();
  auto r = record(b, wc::SectionType::Mesh);
  r.size = b.size();
  set_record(b, wc::SectionType::Mesh, r);
  reseal(b);
  expect_error(b, ErrorCode::OutOfBounds, "section mesh");
}

TEST(ContainerReaderErrors, SectionOffsetPastEndOfFileIsOutOfBounds) {
  auto b = good();
  auto r = record(b, wc::SectionType::AtlasLayout);
  r.offset = 1ull << 40;
  set_record(b, wc::SectionType::AtlasLayout, r);
  reseal(b);
  expect_error(b, ErrorCode::OutOfBounds, "past the end");
}

TEST(ContainerReaderErrors, OverflowingOffsetPlusSize) {
  auto b = good();
  auto r = record(b, wc::SectionType::Mesh);
  r.offset = std::numeric_limits<uint64_t>::max() - 255;  // aligned, and + size wraps
  r.size = 1024;
  set_record(b, wc::SectionType::Mesh, r);
  reseal(b);
  expect_error(b, ErrorCode::OutOfBounds, "overflows");
}

TEST(ContainerReaderErrors, SectionOverlappingTableIsOutOfBounds) {
  auto b = good();
  auto r = record(b, wc::SectionType::Metadata);
  r.offset = 0;
  set_record(b, wc::SectionType::Metadata, r);
  reseal(b);
  expect_error(b, ErrorCode::OutOfBounds, "overlaps the header");
}

TEST(ContainerReaderErrors, MisalignedSection) {
  auto b = good();
  auto r = record(b, wc::SectionType::Specular);
  r.offset += 8;
  r.size -= 8;
  set_record(b, wc::SectionType::Specular, r);
  reseal(b);
  expect_error(b, ErrorCode::InvalidData, "alignment");
}

TEST(ContainerReaderErrors, OverlappingSections) {
  auto b = good();
  auto mesh = record(b, wc::SectionType::Mesh);
  auto atlas = record(b, wc::SectionType::AtlasLayout);
  mesh.size = atlas.offset - mesh.offset + 16;  // runs into the atlas
  set_record(b, wc::SectionType::Mesh, mesh);
  reseal(b);
  expect_error(b, ErrorCode::InvalidData, "overlaps");
}

TEST(ContainerReaderErrors, NonZeroPaddingAndTrailingBytes) {
  auto b = good();
  auto meta = record(b, wc::SectionType::Metadata);
  b[meta.offset - 1] = 0x5A;  // the gap between the table and the first section
  expect_error(b, ErrorCode::InvalidData, "padding");
  b = good();
  b.push_back(0);
  expect_error(b, ErrorCode::InvalidData, "trailing");
}

TEST(ContainerReaderErrors, ChecksumMismatch) {
  auto b = good();
  auto r = record(b, wc::SectionType::Coefficients);
  b[r.offset + r.size / 2] ^= 0x10;
  expect_error(b, ErrorCode::ChecksumMismatch, "section coefficients");
  b = good();
  b[20] ^= 1;  // header field
  expect_error(b, ErrorCode::ChecksumMismatch, "header checksum");
  b = good();
  b[64 + 8] ^= 1;  // first record's offset
  expect_error(b, ErrorCode::ChecksumMismatch, "table checksum");
}

TEST(ContainerReaderErrors, ChecksumSkipLetsPayloadValidationRun) {
  auto b = good();
  auto r = record(b, wc::SectionType::Specular);
  put<float>(b, r.offset + offsetof(wc::SpecularHeader, sigma), -1.f);
  expect_error(b, ErrorCode::ChecksumMismatch, "section specular");
  auto skipped = wc::parse_container(b, kName, {wc::ChecksumPolicy::Skip});
  ASSERT_FALSE(skipped.ok());
  EXPECT_EQ(skipped.error().code(), ErrorCode::InvalidData);
  EXPECT_NE(skipped.error().message().find("sigma"), std::string::npos);
}

TEST(ContainerReaderErrors, UnsupportedMajorVersion) {
  auto b = good();
  auto h = get<wc::FileHeader>(b, 0);
  h.major = 2;
  put(b, 0, h);  // refused before the checksum is even looked at
  expect_error(b, ErrorCode::UnsupportedVersion, "version 2.0");
  b = good();
  auto r = record(b, wc::SectionType::Mesh);
  r.payload_major = 3;
  set_record(b, wc::SectionType::Mesh, r);
  reseal(b);
  expect_error(b, ErrorCode::UnsupportedVersion, "section mesh");
}

TEST(ContainerReaderErrors, UnknownRequiredFlagOrSectionIsUnsupported) {
  auto b = good();
  auto h = get<wc::FileHeader>(b, 0);
  h.flags = 1;
  put(b, 0, h);
  reseal(b);
  expect_error(b, ErrorCode::Unsupported, "required flags");
  auto w = wc::make_writer(wtex_test::make_sample_contents());
  ASSERT_TRUE(w.ok());
  w->add_raw(wc::RawSection{0x777, 1, 0, wc::kSectionFlagRequired, {1, 2, 3}});
  expect_error(w->build().value(), ErrorCode::Unsupported, "marked required");
}

TEST(ContainerReaderErrors, SectionCountAboveCap) {
  auto b = good();
  auto h = get<wc::FileHeader>(b, 0);
  h.section_count = wc::limits::kMaxSections + 1;
  put(b, 0, h);
  reseal(b);
  expect_error(b, ErrorCode::LimitExceeded, "sections, above the limit");
}

TEST(ContainerReaderErrors, PayloadCountsAboveCap) {
  expect_error(patched(wc::SectionType::Mesh,
                       [](auto& p) { put<uint32_t>(p, offsetof(wc::MeshHeader, vertex_count), wc::limits::kMaxVertices + 1); }),
               ErrorCode::LimitExceeded, "section mesh");
  expect_error(patched(wc::SectionType::Coefficients,
                       [](auto& p) { put<uint64_t>(p, offsetof(wc::CoefficientsHeader, entry_count), wc::limits::kMaxEntries + 1); }),
               ErrorCode::LimitExceeded, "section coefficients");
  // A count below the cap but above what the payload holds is out of bounds, before any allocation.
  expect_error(patched(wc::SectionType::Coefficients,
                       [](auto& p) { put<uint64_t>(p, offsetof(wc::CoefficientsHeader, entry_count), 1u << 30); }),
               ErrorCode::OutOfBounds, "entries");
}

TEST(ContainerReaderErrors, MissingRequiredSection) {
  wc::ContainerContents c = wtex_test::make_sample_contents();
  wc::ContainerWriter w;
  w.add_raw({static_cast<uint32_t>(wc::SectionType::Metadata), 1, 0, 0,
             wtex_test::section_payload(c, wc::SectionType::Metadata)});
  w.add_raw({static_cast<uint32_t>(wc::SectionType::Mesh), 1, 0, 0, wtex_test::section_payload(c, wc::SectionType::Mesh)});
  expect_error(w.build().value(), ErrorCode::NotFound, "required section atlas");
}

TEST(ContainerReaderErrors, DuplicateSection) {
  auto w = wc::make_writer(wtex_test::make_sample_contents());
  ASSERT_TRUE(w.ok());
  ASSERT_TRUE(w->add_specular(*wtex_test::make_sample_contents().specular).ok());
  expect_error(w->build().value(), ErrorCode::InvalidData, "second section");
}

TEST(ContainerReaderErrors, MalformedMetadataJson) {
  auto make = [](const std::string& text) {
    return patched(wc::SectionType::Metadata, [&](auto& p) { p.assign(text.begin(), text.end()); });
  };
  expect_error(make("{\"schema\": \"wtex-metadata\", "), ErrorCode::InvalidData, "section metadata");
  expect_error(make("[1, 2]"), ErrorCode::InvalidData, "not an object");
  expect_error(make("{\"schema\": \"wtex-metadata\", \"schema_version\": 1, \"method\": \"\xff\xfe\"}"),
               ErrorCode::InvalidData, "malformed JSON");
  expect_error(make("{\"schema\": \"wtex-metadata\", \"schema_version\": 1, \"sampling_axes\": []}"),
               ErrorCode::InvalidData, "\"method\" is missing");
  expect_error(make(std::string(200, '[') + std::string(200, ']')), ErrorCode::LimitExceeded, "nests deeper");
}

TEST(ContainerReaderErrors, MeshIndexOutOfRange) {
  auto b = patched(wc::SectionType::Mesh, [](auto& p) {
    auto h = get<wc::MeshHeader>(p, 0);
    put<uint32_t>(p, h.indices_offset + 4 * 7, 6);  // face 2, corner 1; there are 6 vertices
  });
  expect_error(b, ErrorCode::OutOfBounds, "face 2 corner 1 uses vertex 6");
}

TEST(ContainerReaderErrors, NaNInMeshPositions) {
  auto b = patched(wc::SectionType::Mesh, [](auto& p) {
    auto h = get<wc::MeshHeader>(p, 0);
    put<float>(p, h.positions_offset + 4 * 10, std::nanf(""));
  });
  expect_error(b, ErrorCode::InvalidData, "position of vertex 3 is not finite");
}

TEST(ContainerReaderErrors, MeshArrayPastPayload) {
  auto b = patched(wc::SectionType::Mesh, [](auto& p) {
    put<uint64_t>(p, offsetof(wc::MeshHeader, indices_offset), p.size() - 16);
  });
  expect_error(b, ErrorCode::OutOfBounds, "indices");
}

TEST(ContainerReaderErrors, AtlasPatchOutsideAtlas) {
  auto b = patched(wc::SectionType::AtlasLayout, [](auto& p) {
    auto h = get<wc::AtlasHeader>(p, 0);
    put<uint32_t>(p, h.origins_offset + 8 * 3, 5);  // face 3's x: 5 + 4 > 8
  });
  expect_error(b, ErrorCode::OutOfBounds, "patch of face 3");
  // x + m must not wrap around 32 bits.
  b = patched(wc::SectionType::AtlasLayout, [](auto& p) {
    auto h = get<wc::AtlasHeader>(p, 0);
    put<uint32_t>(p, h.origins_offset + 8 * 1 + 4, 0xFFFFFFFEu);
  });
  expect_error(b, ErrorCode::OutOfBounds, "patch of face 1");
}

TEST(ContainerReaderErrors, AtlasAndMeshFaceCountsDiffer) {
  wc::ContainerContents c = wtex_test::make_sample_contents();
  c.atlas.origins.pop_back();
  c.atlas.face_flags.pop_back();
  c.coefficients.reset();
  auto w = wc::make_writer(c);
  ASSERT_TRUE(w.ok());
  expect_error(w->build().value(), ErrorCode::InvalidData, "3 patches but the mesh has 4 faces");
}

TEST(ContainerReaderErrors, BlockEntryRangeOutOfBounds) {
  auto b = patched(wc::SectionType::Coefficients, [](auto& p) {
    auto h = get<wc::CoefficientsHeader>(p, 0);
    uint64_t last = h.block_table_offset + (h.block_count - 1) * sizeof(wc::BlockRecord);
    auto r = get<wc::BlockRecord>(p, last);
    r.entry_count += 1;
    put(p, last, r);
  });
  expect_error(b, ErrorCode::OutOfBounds, "entry range");
}

TEST(ContainerReaderErrors, BlockEntryRangesOverlap) {
  auto b = patched(wc::SectionType::Coefficients, [](auto& p) {
    auto h = get<wc::CoefficientsHeader>(p, 0);
    uint64_t second = h.block_table_offset + sizeof(wc::BlockRecord);
    auto r = get<wc::BlockRecord>(p, second);
    r.first_entry -= 1;
    put(p, second, r);
  });
  expect_error(b, ErrorCode::InvalidData, "overlaps the previous block");
}

TEST(ContainerReaderErrors, PackedIndexOutsideBlockShape) {
  auto b = patched(wc::SectionType::Coefficients, [](auto& p) {
    auto h = get<wc::CoefficientsHeader>(p, 0);
    // x and y take 2 bits each; sample 64 is one past 8 x 8 samples.
    put<uint32_t>(p, h.entries_offset, 64u << 4);
  });
  expect_error(b, ErrorCode::OutOfBounds, "sample 64) is outside the block shape");
}

TEST(ContainerReaderErrors, EntriesNotSortedByMagnitude) {
  auto b = patched(wc::SectionType::Coefficients, [](auto& p) {
    auto h = get<wc::CoefficientsHeader>(p, 0);
    put<float>(p, h.entries_offset + sizeof(wc::EntryRecord) + 4, 1e6f);  // entry 1 bigger than entry 0
  });
  expect_error(b, ErrorCode::InvalidData, "larger in magnitude");
}

TEST(ContainerReaderErrors, NaNCoefficientValue) {
  auto b = patched(wc::SectionType::Coefficients, [](auto& p) {
    auto h = get<wc::CoefficientsHeader>(p, 0);
    put<float>(p, h.entries_offset + 4, std::nanf(""));
  });
  expect_error(b, ErrorCode::InvalidData, "entry 0 value is not finite");
}

TEST(ContainerReaderErrors, BlockForMissingFace) {
  auto b = patched(wc::SectionType::Coefficients, [](auto& p) {
    auto h = get<wc::CoefficientsHeader>(p, 0);
    uint64_t last = h.block_table_offset + (h.block_count - 1) * sizeof(wc::BlockRecord);
    put<uint32_t>(p, last, 4);  // face 4 of a 4-face mesh (still sorted)
  });
  expect_error(b, ErrorCode::OutOfBounds, "face 4, not below the 4 faces");
}

TEST(ContainerReaderErrors, SamplingAxesDisagreeWithBlockShape) {
  wc::ContainerContents c = wtex_test::make_sample_contents();
  c.metadata.sampling_axes[1].values.push_back(75);
  auto w = wc::make_writer(c);
  ASSERT_TRUE(w.ok());
  expect_error(w->build().value(), ErrorCode::InvalidData, "sampling axis 'light_zenith'");
}

TEST(ContainerReaderErrors, DiffuseAndSpecularValuesValidated) {
  expect_error(patched(wc::SectionType::Diffuse,
                       [](auto& p) {
                         auto h = get<wc::DiffuseHeader>(p, 0);
                         put<float>(p, h.data_offset + 8, std::numeric_limits<float>::infinity());
                       }),
               ErrorCode::InvalidData, "section diffuse");
  expect_error(patched(wc::SectionType::Diffuse, [](auto& p) { put<uint32_t>(p, offsetof(wc::DiffuseHeader, codec), 9); }),
               ErrorCode::Unsupported, "unknown diffuse codec 9");
  expect_error(patched(wc::SectionType::Specular, [](auto& p) { put<uint32_t>(p, offsetof(wc::SpecularHeader, model), 5); }),
               ErrorCode::Unsupported, "unknown specular model 5");
  expect_error(patched(wc::SectionType::Specular,
                       [](auto& p) { put<float>(p, offsetof(wc::SpecularHeader, sigma), 0.f); }),
               ErrorCode::InvalidData, "sigma");
}

TEST(ContainerReaderErrors, PayloadShorterThanItsHeader) {
  expect_error(patched(wc::SectionType::AtlasLayout, [](auto& p) { p.resize(10); }), ErrorCode::Truncated, "section atlas");
}

TEST(ContainerReaderErrors, MissingFileIsNotFound) {
  auto r = wc::read_container("/nonexistent-dir/none.wtex");
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().code(), ErrorCode::NotFound);
  EXPECT_NE(r.error().message().find("/nonexistent-dir/none.wtex"), std::string::npos);
}
