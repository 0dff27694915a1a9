#include "common/image/exr_io.h"

#include <ImfChannelList.h>
#include <ImfFrameBuffer.h>
#include <ImfHeader.h>
#include <ImfIO.h>
#include <ImfInputFile.h>
#include <ImfOutputFile.h>
#include <ImfCompression.h>

#include <algorithm>
#include <cstring>
#include <exception>
#include <new>
#include <fstream>
#include <string>
#include <system_error>
#include <vector>

#include "common/core/atomic_file.h"
#include "common/image/exr_header_check.h"

namespace wtex {

namespace fs = std::filesystem;

namespace {

// An in-memory, seekable Imf::OStream: OpenEXR writes the whole file here,
// then write_file_atomic puts it on disk in one temp-file-and-rename step,
// so an exception halfway through leaves nothing behind.
class MemoryOStream final : public Imf::OStream {
 public:
  MemoryOStream() : Imf::OStream("memory") {}
  void write(const char c[], int n) override {
    if (n < 0) return;
    const size_t end = pos_ + static_cast<size_t>(n);
    if (end > bytes_.size()) bytes_.resize(end);
    std::memcpy(bytes_.data() + pos_, c, static_cast<size_t>(n));
    pos_ = end;
  }
  uint64_t tellp() override { return pos_; }
  void seekp(uint64_t pos) override { pos_ = static_cast<size_t>(pos); }
  const std::string& bytes() const { return bytes_; }

 private:
  std::string bytes_;
  size_t pos_ = 0;
};

// The channel names we read for each layout, in interleaved order.
std::vector<std::string> pick_channels(const Imf::ChannelList& channels) {
  auto has = [&](const char* name) { return channels.findChannel(name) != nullptr; };
  if (has("R") && has("G") && has("B")) {
    if (has("A")) return {"R", "G", "B", "A"};
    return {"R", "G", "B"};
  }
  if (has("Y")) {
    if (has("A")) return {"Y", "A"};
    return {"Y"};
  }
  return {};
}

std::string list_channel_names(const Imf::ChannelList& channels) {
  std::string names;
  for (auto it = channels.begin(); it != channels.end(); ++it) {
    if (!names.empty()) names += ",";
    names += it.name();
  }
  return names.empty() ? "(none)" : names;
}

}  // namespace

Result<ImageF> read_exr(const fs::path& path) {
  const std::string name = path.string();
  std::error_code ec;
  if (!fs::is_regular_file(path, ec))
    return make_error(ErrorCode::NotFound, name + ": no such file");
  const uint64_t file_size = fs::file_size(path, ec);
  if (ec) return make_error(ErrorCode::Io, name + ": cannot stat: " + ec.message());
  {
    // The data window is checked before OpenEXR opens the file (and sizes
    // its buffers by it): exr_header_check.h.
    std::string head(static_cast<size_t>(std::min<uint64_t>(file_size, kMaxExrHeaderBytes)), '\0');
    std::ifstream in(path, std::ios::binary);
    in.read(head.data(), static_cast<std::streamsize>(head.size()));
    if (!in) return make_error(ErrorCode::Io, name + ": cannot read the OpenEXR header");
    WTEX_TRY(check_exr_headers(head, name));
  }
  try {
    Imf::InputFile file(path.c_str());
    const Imath::Box2i dw = file.header().dataWindow();
    // Widths computed in 64 bits: a hostile window can overflow int.
    const long long w = static_cast<long long>(dw.max.x) - dw.min.x + 1;
    const long long h = static_cast<long long>(dw.max.y) - dw.min.y + 1;
    if (w <= 0 || h <= 0 || w > kMaxImageDimension || h > kMaxImageDimension)
      return make_error(ErrorCode::LimitExceeded,
                        name + ": data window " + std::to_string(w) + "x" + std::to_string(h) +
                            " is empty or exceeds the limit of " +
                            std::to_string(kMaxImageDimension) + " per side");
    const std::vector<std::string> picked = pick_channels(file.header().channels());
    if (picked.empty())
      return make_error(ErrorCode::Unsupported,
                        name + ": channels " + list_channel_names(file.header().channels()) +
                            " (need R,G,B[,A] or Y[,A])");
    const int channels = static_cast<int>(picked.size());
    WTEX_TRY(check_image_shape(static_cast<int>(w), static_cast<int>(h), channels, name));
    // No codec packs more than kMaxExrExpansion decoded bytes per file byte,
    // so a small file declaring a large image is damaged: refuse it before
    // allocating the pixels.
    const uint64_t decoded = static_cast<uint64_t>(w) * static_cast<uint64_t>(h) * static_cast<uint64_t>(channels) * 4;
    if (decoded / kMaxExrExpansion > file_size)
      return make_error(ErrorCode::Truncated,
                        name + ": " + std::to_string(file_size) + " bytes cannot hold a " + std::to_string(w) + "x" +
                            std::to_string(h) + " image (" + std::to_string(decoded) +
                            " bytes decoded; the limit is " + std::to_string(kMaxExrExpansion) +
                            " decoded bytes per file byte)");
    ImageF image(static_cast<int>(w), static_cast<int>(h), channels);

    const size_t xstride = sizeof(float) * static_cast<size_t>(channels);
    const size_t ystride = xstride * static_cast<size_t>(w);
    Imf::FrameBuffer fb;
    for (int c = 0; c < channels; ++c) {
      // OpenEXR addresses pixel (x, y) with absolute data-window
      // coordinates. Slice::Make shifts the base by the window origin in
      // integer arithmetic; shifting a pointer here would be undefined for a
      // far-off origin (the EXR fuzzer found one: pointer overflow).
      fb.insert(picked[static_cast<size_t>(c)],
                Imf::Slice::Make(Imf::FLOAT, image.data.data() + c, dw, xstride, ystride, 1, 1, 0.0));
    }
    file.setFrameBuffer(fb);
    file.readPixels(dw.min.y, dw.max.y);
    WTEX_TRY(check_image_finite(image, name));
    return image;
  } catch (const std::bad_alloc&) {
    // Memory ran out: the file need not be at fault, so not InvalidData.
    return make_error(ErrorCode::OutOfMemory, name + ": out of host memory reading the image (std::bad_alloc)");
  } catch (const std::exception& e) {
    return make_error(ErrorCode::InvalidData, name + ": OpenEXR: " + e.what());
  }
}

Status write_exr(const ImageF& image, const fs::path& path, ExrCompression compression) {
  const std::string name = path.string();
  WTEX_TRY(check_image_shape(image.width, image.height, image.channels, name));
  if (image.data.size() != image.pixel_count() * static_cast<size_t>(image.channels))
    return make_error(ErrorCode::InvalidArgument, name + ": image buffer size does not match " +
                                                      "its width*height*channels");
  WTEX_TRY(check_image_finite(image, name));
  static const char* const kNames[4][4] = {
      {"Y"}, {"Y", "A"}, {"R", "G", "B"}, {"R", "G", "B", "A"}};
  const char* const* names = kNames[image.channels - 1];
  MemoryOStream stream;
  try {
    Imf::Header header(image.width, image.height);
    header.compression() =
        compression == ExrCompression::Zip ? Imf::ZIP_COMPRESSION : Imf::NO_COMPRESSION;
    for (int c = 0; c < image.channels; ++c)
      header.channels().insert(names[c], Imf::Channel(Imf::FLOAT));
    const size_t xstride = sizeof(float) * static_cast<size_t>(image.channels);
    const size_t ystride = xstride * static_cast<size_t>(image.width);
    Imf::FrameBuffer fb;
    for (int c = 0; c < image.channels; ++c) {
      // OpenEXR's Slice takes a non-const pointer even for output.
      char* base = const_cast<char*>(reinterpret_cast<const char*>(image.data.data() + c));
      fb.insert(names[c], Imf::Slice(Imf::FLOAT, base, xstride, ystride));
    }
    Imf::OutputFile out(stream, header);
    out.setFrameBuffer(fb);
    out.writePixels(image.height);
  } catch (const std::bad_alloc&) {
    return make_error(ErrorCode::OutOfMemory, name + ": out of host memory writing the image (std::bad_alloc)");
  } catch (const std::exception& e) {
    return make_error(ErrorCode::Io, name + ": OpenEXR: " + e.what());
  }
  return write_file_atomic(path, stream.bytes());
}

}  // namespace wtex
