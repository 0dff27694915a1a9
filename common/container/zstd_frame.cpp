#include "common/container/zstd_frame.h"

#include <zstd.h>
#include <zstd_errors.h>

namespace wtex::container {

namespace {
constexpr uint64_t kMaxZstdExpansion = 32768;
}  // namespace

namespace {

// One compression context per thread, kept: a new one per call allocates and
// faults in its tables each time (at level 15, most of a size search's
// compression time). ZSTD_compressCCtx gives ZSTD_compress's bytes.
struct CompressionContext {
  ZSTD_CCtx* cctx = ZSTD_createCCtx();
  ~CompressionContext() { ZSTD_freeCCtx(cctx); }
};

}  // namespace

Result<std::vector<uint8_t>> zstd_compress(std::span<const uint8_t> raw, int level) {
  thread_local CompressionContext context;
  if (!context.cctx) return make_error(ErrorCode::OutOfMemory, "zstd compression: no memory for a context");
  std::vector<uint8_t> out(ZSTD_compressBound(raw.size()));
  const size_t n = ZSTD_compressCCtx(context.cctx, out.data(), out.size(), raw.data(), raw.size(), level);
  if (ZSTD_isError(n)) return make_error(ErrorCode::InvalidArgument, std::string("zstd compression failed: ") + ZSTD_getErrorName(n));
  out.resize(n);
  return out;
}

Result<std::vector<uint8_t>> zstd_decompress(std::span<const uint8_t> frame, uint64_t declared_size,
                                             const std::string& where) {
  // The frame must end exactly where the payload says it does: a shorter
  // frame is a cut file, trailing bytes would be unchecked data.
  const size_t frame_size = ZSTD_findFrameCompressedSize(frame.data(), frame.size());
  if (ZSTD_isError(frame_size))
    return make_error(ZSTD_getErrorCode(frame_size) == ZSTD_error_srcSize_wrong ? ErrorCode::Truncated : ErrorCode::InvalidData,
                      where + ": zstd stream is truncated or corrupt (" + ZSTD_getErrorName(frame_size) + ")");
  if (frame_size != frame.size())
    return make_error(ErrorCode::InvalidData, where + ": zstd frame ends " + std::to_string(frame.size() - frame_size) +
                                                  " bytes before the stream the header declares");
  const unsigned long long content = ZSTD_getFrameContentSize(frame.data(), frame.size());
  // The writer always records the content size; without it the buffer below
  // would be sized by the header alone, however few bytes the frame has.
  if (content == ZSTD_CONTENTSIZE_UNKNOWN || content == ZSTD_CONTENTSIZE_ERROR)
    return make_error(ErrorCode::InvalidData, where + ": zstd frame does not record its content size");
  // No zstd block turns fewer than 4 bytes (3-byte header + 1 RLE byte) into
  // its 128 KiB maximum, so a frame never expands more than 32768-fold: a
  // declared size beyond that is a damaged or hostile header, refused before
  // the buffer is allocated.
  if (declared_size / kMaxZstdExpansion > frame.size())
    return make_error(ErrorCode::InvalidData, where + ": a zstd frame of " + std::to_string(frame.size()) +
                                                  " bytes cannot hold the " + std::to_string(declared_size) +
                                                  " bytes the header declares");
  if (content != declared_size)
    return make_error(ErrorCode::InvalidData, where + ": zstd frame holds " + std::to_string(content) +
                                                  " bytes, the header declares " + std::to_string(declared_size));
  std::vector<uint8_t> out(declared_size);
  const size_t n = ZSTD_decompress(out.data(), out.size(), frame.data(), frame.size());
  if (ZSTD_isError(n))
    return make_error(ErrorCode::InvalidData, where + ": zstd stream is corrupt (" + ZSTD_getErrorName(n) + ")");
  if (n != declared_size)
    return make_error(ErrorCode::InvalidData, where + ": zstd stream holds " + std::to_string(n) +
                                                  " bytes, the header declares " + std::to_string(declared_size));
  return out;
}

}  // namespace wtex::container
