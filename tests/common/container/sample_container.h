// Shared by the container tests: a small container holding every section,
// and byte-level helpers to craft damaged variants of it.
#pragma once

#include <cstdint>
#include <cstring>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "common/container/container_writer.h"
#include "common/container/format.h"

namespace wtex_test {

namespace wc = wtex::container;

enum class Storage { Float, Paper };

// 6 vertices, 4 faces, 4x4 patches in an 8x8 atlas, rank-4 residual blocks
// (x, y, 8 periodic turntable views, 6 light positions padded to 8).
wc::ContainerContents make_sample_contents(Storage storage = Storage::Float);

// The sample with faces 1 and 2 shrunk to 2x2 patches at (4, 0) and (6, 0)
// (an atlas of mixed sides, docs/container.md §2.3.1): their blocks' entries
// are moved into the 2x2 corner.
wc::ContainerContents make_mixed_sample_contents();

// The serialized file of `contents` (asserts success).
std::vector<uint8_t> build_bytes(const wc::ContainerContents& contents);

// The same file, but the payload of section `type` is edited by `patch`
// first; checksums are computed after the edit, so only the payload
// validation can catch it.
std::vector<uint8_t> build_with_patched_payload(const wc::ContainerContents& contents, wc::SectionType type,
                                                const std::function<void(std::vector<uint8_t>&)>& patch);

// The serialized payload of one section of `contents`.
std::vector<uint8_t> section_payload(const wc::ContainerContents& contents, wc::SectionType type);

template <typename T>
T get(const std::vector<uint8_t>& b, uint64_t offset) {
  T v;
  std::memcpy(&v, b.data() + offset, sizeof(T));
  return v;
}
template <typename T>
void put(std::vector<uint8_t>& b, uint64_t offset, T v) {
  std::memcpy(b.data() + offset, &v, sizeof(T));
}

// Byte offset of section record i in the table.
uint64_t record_offset(const std::vector<uint8_t>& file, size_t i);
// Index of the first section of `type` in the table.
size_t section_index(const std::vector<uint8_t>& file, wc::SectionType type);

// Recomputes the table and header checksums after a test edited them, so the
// reader gets past those checks to the one under test.
void reseal(std::vector<uint8_t>& file);

std::filesystem::path scratch_dir(const std::string& name);

}  // namespace wtex_test
