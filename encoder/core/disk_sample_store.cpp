#include "encoder/core/disk_sample_store.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "encoder/core/residual_blocks.h"

namespace wtex::encoder {

namespace fs = std::filesystem;

namespace {

constexpr uint32_t kShadowFreeBit = 0x80000000u;

// Record layout (little-endian host order, never leaves this process):
// texel u32, grid u32 with the shadow-free flag in bit 31, diffuse and
// specular as 6 float32 — the cache's values bit for bit.
void encode_record(const CachedSample& s, unsigned char* out) {
  const uint32_t grid = s.grid | (s.shadow_free ? kShadowFreeBit : 0u);
  const float v[6] = {s.diffuse.x, s.diffuse.y, s.diffuse.z, s.specular.x, s.specular.y, s.specular.z};
  std::memcpy(out, &s.texel, 4);
  std::memcpy(out + 4, &grid, 4);
  std::memcpy(out + 8, v, sizeof v);
}

CachedSample decode_record(const unsigned char* in) {
  CachedSample s;
  uint32_t grid = 0;
  float v[6];
  std::memcpy(&s.texel, in, 4);
  std::memcpy(&grid, in + 4, 4);
  std::memcpy(v, in + 8, sizeof v);
  s.grid = grid & ~kShadowFreeBit;
  s.shadow_free = (grid & kShadowFreeBit) != 0;
  s.diffuse = {v[0], v[1], v[2]};
  s.specular = {v[3], v[4], v[5]};
  return s;
}

static_assert(DiskSampleStore::kRecordBytes == 8 + 6 * sizeof(float));

std::string errno_text() { return std::strerror(errno); }

// Per-thread byte buffers: one face's records.
std::vector<unsigned char>& thread_bytes() {
  thread_local std::vector<unsigned char> bytes;
  return bytes;
}

}  // namespace

DiskSampleStore::DiskSampleStore(int fd, std::string what, size_t faces)
    : fd_(fd), what_(std::move(what)), extents_(faces) {}

DiskSampleStore::~DiskSampleStore() {
  if (fd_ >= 0) ::close(fd_);
}

Result<std::unique_ptr<DiskSampleStore>> DiskSampleStore::create(const fs::path& dir, size_t faces) {
  std::string name = (dir / ("wtex-samples." + std::to_string(::getpid()) + ".XXXXXX")).string();
  const int fd = ::mkstemp(name.data());
  if (fd < 0)
    return make_error(ErrorCode::Io, dir.string() + ": cannot create the temporary sample store: " + errno_text() +
                                         " (set TMPDIR to a writable folder, or --sample-store memory)");
  // Unlinked at once: nothing to clean up on any exit, even SIGKILL.
  if (::unlink(name.c_str()) != 0) {
    const std::string why = errno_text();
    ::close(fd);
    return make_error(ErrorCode::Io, name + ": cannot unlink the temporary sample store: " + why);
  }
  return std::unique_ptr<DiskSampleStore>(new DiskSampleStore(fd, name + " (deleted)", faces));
}

Status DiskSampleStore::write_face(size_t face, const std::vector<CachedSample>& samples) {
  std::vector<unsigned char>& bytes = thread_bytes();
  bytes.resize(samples.size() * kRecordBytes);
  for (size_t i = 0; i < samples.size(); ++i) encode_record(samples[i], bytes.data() + i * kRecordBytes);
  const uint64_t offset = end_.fetch_add(bytes.size());
  extents_[face] = {offset, samples.size()};
  size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t n = ::pwrite(fd_, bytes.data() + done, bytes.size() - done, static_cast<off_t>(offset + done));
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0)
      return make_error(ErrorCode::Io, what_ + ": writing the samples of face " + std::to_string(face) +
                                           " failed: " + (n < 0 ? errno_text() : std::string("no space written")));
    done += static_cast<size_t>(n);
  }
  return ok_status();
}

uint64_t DiskSampleStore::valid_samples() const {
  uint64_t n = 0;
  for (const Extent& e : extents_) n += e.count;
  return n;
}

Status DiskSampleStore::read_face(size_t face, std::vector<CachedSample>& out) const {
  const Extent e = extents_[face];
  std::vector<unsigned char>& bytes = thread_bytes();
  bytes.resize(e.count * kRecordBytes);
  size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t n = ::pread(fd_, bytes.data() + done, bytes.size() - done, static_cast<off_t>(e.offset + done));
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0)
      return make_error(ErrorCode::Io, what_ + ": reading the samples of face " + std::to_string(face) + " failed: " +
                                           (n < 0 ? errno_text() : std::string("the file ends early")));
    done += static_cast<size_t>(n);
  }
  out.resize(e.count);
  for (size_t i = 0; i < e.count; ++i) out[i] = decode_record(bytes.data() + i * kRecordBytes);
  return ok_status();
}

Status DiskSampleStore::visit(size_t face, const SampleVisitor& visit) const {
  thread_local std::vector<CachedSample> samples;
  WTEX_TRY(read_face(face, samples));
  for (const CachedSample& s : samples) visit(s);
  return ok_status();
}

Status DiskSampleStore::scatter(const ResidualContext& ctx, size_t face, const ChannelBlocks& blocks,
                                std::vector<uint8_t>& present) const {
  thread_local std::vector<CachedSample> samples;
  WTEX_TRY(read_face(face, samples));
  scatter_samples(ctx, face, samples, blocks, present);
  return ok_status();
}

}  // namespace wtex::encoder
