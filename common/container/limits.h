// Caps the reader checks before it allocates or loops over anything a file
// declares. They bound the damage a hostile or corrupt file can do (memory,
// time) while staying far above what the paper's data needs (4,096 faces of
// 16x16 texels, a 32x16x32x16 4-D BRDF). docs/container.md lists them.
#pragma once

#include <cstdint>

namespace wtex::container::limits {

inline constexpr uint64_t kMaxFileBytes = 16ull << 30;  // read_container()
inline constexpr uint32_t kMaxHeaderBytes = 4096;
inline constexpr uint32_t kMaxSectionRecordBytes = 1024;
inline constexpr uint32_t kMaxSections = 256;
inline constexpr uint32_t kMinAlignment = 64;
inline constexpr uint32_t kMaxAlignment = 65536;
inline constexpr uint32_t kMaxPayloadHeaderBytes = 4096;

inline constexpr uint64_t kMaxMetadataBytes = 16ull << 20;
inline constexpr int kMaxJsonDepth = 64;
inline constexpr uint32_t kMaxSamplingAxes = 6;  // rank 8 minus x and y
inline constexpr uint64_t kMaxAxisValues = 1u << 16;

inline constexpr uint32_t kMaxVertices = 1u << 24;
inline constexpr uint32_t kMaxFaces = 1u << 24;

inline constexpr uint32_t kMaxPatchSize = 1024;
inline constexpr uint32_t kMaxAtlasSide = 65536;
inline constexpr uint32_t kMaxChannels = 4;

inline constexpr uint32_t kMaxAxisLength = 1u << 16;
inline constexpr uint32_t kMaxLevels = 16;
inline constexpr uint32_t kMaxBlocks = 1u << 26;  // kMaxFaces x kMaxChannels
inline constexpr uint64_t kMaxEntries = 1ull << 31;
// EntryEncoding::Compact: the declared decompressed stream, and the expanded
// block table + entries the reader builds from it, are checked against these
// before anything is allocated.
inline constexpr uint64_t kMaxCompactRawBytes = 1ull << 30;
inline constexpr uint64_t kMaxCompactExpandedBytes = 4ull << 30;
// DiffuseCodec::Coded: the decompressed quantized albedo coefficients.
inline constexpr uint64_t kMaxCodedAlbedoRawBytes = 1ull << 30;

}  // namespace wtex::container::limits
