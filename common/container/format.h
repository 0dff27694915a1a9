// On-disk records of the .wtex container, version 1.0 (docs/container.md).
//
// Every record is written once here, with explicit reserved fields instead of
// compiler padding, and static_asserts pin its size and field offsets: the
// writer memcpy's these structs to disk and the reader memcpy's them back, and
// a GPU upload maps the same bytes. All multi-byte fields are little-endian.
#pragma once

#include <bit>
#include <cstddef>
#include <cstdint>

namespace wtex::container {

// Records are copied byte for byte; a big-endian port would have to swap them.
static_assert(std::endian::native == std::endian::little,
              "the .wtex reader/writer copy little-endian records verbatim");

// ---------------------------------------------------------------- file level

// PNG-style signature: the high byte catches 7-bit transfers, CR LF and the
// lone LF catch text-mode newline translation, 0x1A stops DOS `type`.
inline constexpr uint8_t kMagic[8] = {0x89, 'W', 'T', 'X', '\r', '\n', 0x1A, '\n'};
inline constexpr uint16_t kMajorVersion = 1;  // a different major is refused
inline constexpr uint16_t kMinorVersion = 0;  // newer minors are readable
inline constexpr uint32_t kDefaultAlignment = 256;

// Header flags: the low 16 bits are "required" (a reader that does not know a
// set bit must refuse the file), the high 16 bits are hints it may ignore.
// Version 1.0 defines none.
inline constexpr uint32_t kRequiredHeaderFlagsMask = 0x0000FFFFu;

struct FileHeader {
  uint8_t magic[8];
  uint16_t major;
  uint16_t minor;
  uint32_t flags;
  uint32_t header_size;          // >= sizeof(FileHeader); larger in newer minors
  uint32_t section_record_size;  // >= sizeof(SectionRecord); larger in newer minors
  uint32_t section_count;
  uint32_t alignment;            // every section offset is a multiple of this
  uint64_t section_table_offset;
  uint64_t file_size;            // exact size of the file in bytes
  uint64_t table_checksum;       // XXH3-64 of the whole section table
  uint64_t header_checksum;      // XXH3-64 of the header with this field zeroed
};
static_assert(sizeof(FileHeader) == 64);
static_assert(offsetof(FileHeader, major) == 8);
static_assert(offsetof(FileHeader, flags) == 12);
static_assert(offsetof(FileHeader, section_count) == 24);
static_assert(offsetof(FileHeader, section_table_offset) == 32);
static_assert(offsetof(FileHeader, file_size) == 40);
static_assert(offsetof(FileHeader, table_checksum) == 48);
static_assert(offsetof(FileHeader, header_checksum) == 56);

enum class SectionType : uint32_t {
  Metadata = 1,
  Mesh = 2,
  AtlasLayout = 3,
  Diffuse = 4,
  Specular = 5,
  Coefficients = 6,
  EigenTexture = 7,  // baseline: per-triangle PCA (eigen_texture_section.h)
  Jpeg2000 = 8,      // baseline: one OpenJPEG codestream per view (jpeg2000_section.h)
};

// Section flag: a reader that does not know this section's type must refuse
// the file instead of skipping the section.
inline constexpr uint32_t kSectionFlagRequired = 1u;

struct SectionRecord {
  uint32_t type;  // SectionType, or a type this build does not know
  uint16_t payload_major;
  uint16_t payload_minor;
  uint64_t offset;
  uint64_t size;
  uint64_t checksum;  // XXH3-64 of the payload bytes
  uint32_t flags;
  uint32_t reserved0;
  uint64_t reserved1;
};
static_assert(sizeof(SectionRecord) == 48);
static_assert(offsetof(SectionRecord, offset) == 8);
static_assert(offsetof(SectionRecord, size) == 16);
static_assert(offsetof(SectionRecord, checksum) == 24);
static_assert(offsetof(SectionRecord, flags) == 32);

// Arrays inside a payload start on this boundary (relative to the payload,
// which itself is aligned to FileHeader::alignment), so a float or uint32
// array can be read or uploaded in place.
inline constexpr uint64_t kArrayAlignment = 16;

// ------------------------------------------------------------ mesh payload

inline constexpr uint16_t kMeshPayloadMajor = 1;
inline constexpr uint32_t kMeshHasNormals = 1u;  // per-vertex float32 x3
inline constexpr uint32_t kMeshHasUvs = 2u;      // per-corner float32 x2, 3 corners per face

struct MeshHeader {
  uint32_t header_bytes;
  uint32_t vertex_count;
  uint32_t face_count;
  uint32_t flags;
  uint64_t positions_offset;  // vertex_count * 3 float32, tightly packed
  uint64_t normals_offset;    // vertex_count * 3 float32 (if kMeshHasNormals)
  uint64_t uvs_offset;        // face_count * 3 * 2 float32 (if kMeshHasUvs)
  uint64_t indices_offset;    // face_count * 3 uint32
  uint64_t reserved[2];
};
static_assert(sizeof(MeshHeader) == 64);
static_assert(offsetof(MeshHeader, positions_offset) == 16);
static_assert(offsetof(MeshHeader, indices_offset) == 40);

// ----------------------------------------------------- atlas layout payload

inline constexpr uint16_t kAtlasPayloadMajor = 1;
// Atlas payload major 2: faces of different patch sides. The header is the
// same; patch_size is the largest side and reserved1[0] locates one u8 size
// class per face (side = 2^class). Written only when the sides differ, so
// uniform files stay major 1 byte for byte, and a major-1 reader refuses a
// mixed file (UnsupportedVersion) instead of misreading its patches.
inline constexpr uint16_t kAtlasMixedPayloadMajor = 2;
// Atlas payload major 3: the per-face arrays coded (compact storage): one zstd
// frame of varints, the origins as zigzag deltas from the previous face's.
// The header fields change meaning: origins_offset locates the frame,
// face_flags_offset is its size in bytes, size_classes_offset the size it
// decompresses to, and reserved0 bit 0 says whether the stream ends with one
// u8 size class per face (mixed sides).
inline constexpr uint16_t kAtlasCodedPayloadMajor = 3;
inline constexpr uint32_t kAtlasCodedHasSizeClasses = 1u;
// Per-face flag: the encoder saw no valid sample of this face and filled its
// patch from neighbours.
inline constexpr uint32_t kFaceUnobserved = 1u;
// Per-face flag: the face is a parallelogram (corners 0, 1, 2 and
// 1 + 2 − 0) whose patch uses all m × m texels, none mirrored: the one face
// of a texel-session container.
inline constexpr uint32_t kFaceSquarePatch = 2u;
inline constexpr uint32_t kKnownFaceFlags = kFaceUnobserved | kFaceSquarePatch;

struct AtlasHeader {
  uint32_t header_bytes;
  uint32_t face_count;
  uint32_t patch_size;  // m: each face owns an m x m patch
  uint32_t width;
  uint32_t height;
  uint32_t reserved0;
  uint64_t origins_offset;     // face_count * {uint32 x, uint32 y}
  uint64_t face_flags_offset;  // face_count * uint32
  uint64_t size_classes_offset;  // major 2: face_count * uint8; major 1: reserved, 0
  uint64_t reserved1[2];
};
static_assert(sizeof(AtlasHeader) == 64);
static_assert(offsetof(AtlasHeader, size_classes_offset) == 40);
static_assert(offsetof(AtlasHeader, origins_offset) == 24);

// ---------------------------------------------------------- diffuse payload

inline constexpr uint16_t kDiffusePayloadMajor = 1;

struct DiffuseHeader {
  uint32_t header_bytes;
  uint32_t codec;         // DiffuseCodec
  uint32_t width;         // texels, equals the atlas width
  uint32_t height;        // texels, equals the atlas height
  uint32_t channels;      // 1..4, interleaved per texel, rows top to bottom
  uint32_t coded_format;  // DiffuseCodec::Coded only: which coder made the blob
  float scale;            // DiffuseCodec::UInt8Scaled: albedo = byte * scale
  uint32_t reserved0;
  uint64_t data_offset;
  uint64_t data_size;
  uint64_t reserved1[2];
};
static_assert(sizeof(DiffuseHeader) == 64);
static_assert(offsetof(DiffuseHeader, scale) == 24);
static_assert(offsetof(DiffuseHeader, data_offset) == 32);

// --------------------------------------------------------- specular payload

inline constexpr uint16_t kSpecularPayloadMajor = 1;

struct SpecularHeader {
  uint32_t header_bytes;
  uint32_t model;     // SpecularModel
  uint32_t codec;     // SpecularCodec
  uint32_t channels;  // 1..4
  float ks[4];        // SpecularCodec::Float32: K_s per channel
  uint8_t ks_quantized[4];  // SpecularCodec::Paper: K_s = byte * ks_scale
  float ks_scale;
  float sigma;        // surface roughness, radians (eqs. 9, 13)
  float fresnel_ior;  // SpecularModel::TorranceSparrow only; 0 = unused
  uint64_t reserved[2];
};
static_assert(sizeof(SpecularHeader) == 64);
static_assert(offsetof(SpecularHeader, ks) == 16);
static_assert(offsetof(SpecularHeader, ks_quantized) == 32);
static_assert(offsetof(SpecularHeader, sigma) == 40);

// ----------------------------------------------------- coefficients payload

inline constexpr uint16_t kCoefficientsPayloadMajor = 1;
inline constexpr uint32_t kMaxRank = 8;
inline constexpr uint8_t kAxisPeriodic = 1u;  // CoefficientAxisRecord::flags

struct CoefficientAxisRecord {
  uint32_t length;           // transform length (after padding)
  uint32_t original_length;  // data length before padding; the inverse crops to it
  uint8_t levels;            // decomposition levels on this axis (0 = untouched)
  uint8_t wavelet;           // WaveletId
  uint8_t flags;             // kAxisPeriodic
  uint8_t padding;           // PaddingMode used for length > original_length
  uint32_t reserved;
};
static_assert(sizeof(CoefficientAxisRecord) == 16);

struct CoefficientsHeader {
  uint32_t header_bytes;
  uint32_t entry_encoding;  // EntryEncoding
  uint32_t rank;            // 2..8: axis 0 = x, axis 1 = y, then sampling axes
  uint32_t channels;        // channels of the residual (block channel ids are below this)
  uint32_t block_count;
  uint32_t decomposition;  // BlockDecomposition: 0 Mallat (files before the field was named), 1 separable
  uint64_t entry_count;         // total entries of all blocks
  uint64_t block_table_offset;  // block_count * BlockRecord; EntryEncoding::Compact: the zstd frame
  uint64_t entries_offset;      // entry_count * EntryRecord; EntryEncoding::Compact: 0
  uint64_t compact_frame_bytes;  // EntryEncoding::Compact: size of the zstd frame, else 0
  uint64_t compact_raw_bytes;    // EntryEncoding::Compact: its decompressed size, else 0
  CoefficientAxisRecord axes[kMaxRank];  // the first `rank` are used, the rest zero
};
static_assert(sizeof(CoefficientsHeader) == 192);
static_assert(offsetof(CoefficientsHeader, entry_count) == 24);
static_assert(offsetof(CoefficientsHeader, compact_frame_bytes) == 48);
static_assert(offsetof(CoefficientsHeader, axes) == 64);

struct BlockRecord {
  uint32_t face;
  uint32_t channel;
  uint64_t first_entry;  // index (not byte offset) into the entries array
  uint32_t entry_count;
  float scale;           // dequantization: coefficient = stored value * scale
  uint64_t reserved;
};
static_assert(sizeof(BlockRecord) == 32);
static_assert(offsetof(BlockRecord, first_entry) == 8);
static_assert(offsetof(BlockRecord, scale) == 20);

struct EntryRecord {
  uint32_t index;       // packed position, see coefficients_section.h
  uint32_t value_bits;  // float32 or int32 bits, by EntryEncoding
};
static_assert(sizeof(EntryRecord) == 8);

// Name of a section type for messages and wtex-inspect ("unknown" if none).
const char* section_type_name(uint32_t type);

}  // namespace wtex::container
