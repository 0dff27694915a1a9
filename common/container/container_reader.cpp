#include "common/container/container_reader.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <new>

#include "common/container/limits.h"

namespace wtex::container {

namespace {

Error fail(ErrorCode code, const std::string& where, const std::string& what) {
  return make_error(code, where + ": " + what);
}

uint16_t expected_payload_major(SectionType type) {
  switch (type) {
    case SectionType::Metadata: return 1;
    case SectionType::Mesh: return kMeshPayloadMajor;
    case SectionType::AtlasLayout: return kAtlasPayloadMajor;
    case SectionType::Diffuse: return kDiffusePayloadMajor;
    case SectionType::Specular: return kSpecularPayloadMajor;
    case SectionType::Coefficients: return kCoefficientsPayloadMajor;
    case SectionType::EigenTexture: return kEigenTexturePayloadMajor;
    case SectionType::Jpeg2000: return kJpeg2000PayloadMajor;
  }
  return 0;
}

// Finds a section, checks its payload major version, and names it for messages.
struct Located {
  const SectionInfo* info = nullptr;
  std::string where;
};

Result<Located> locate(const ContainerLayout& layout, const std::string& name, SectionType type, bool required) {
  Located l;
  for (size_t i = 0; i < layout.sections.size(); ++i) {
    if (layout.sections[i].record.type != static_cast<uint32_t>(type)) continue;
    l.info = &layout.sections[i];
    l.where = section_context(name, i, static_cast<uint32_t>(type));
    break;
  }
  if (!l.info) {
    if (required)
      return fail(ErrorCode::NotFound, name, std::string("required section ") +
                                                 section_type_name(static_cast<uint32_t>(type)) + " is missing");
    return l;
  }
  const uint16_t major = l.info->record.payload_major;
  const bool mixed_atlas =
      type == SectionType::AtlasLayout && (major == kAtlasMixedPayloadMajor || major == kAtlasCodedPayloadMajor);
  const bool coded_metadata = type == SectionType::Metadata && major == kMetadataCodedPayloadMajor;
  if (major != expected_payload_major(type) && !mixed_atlas && !coded_metadata)
    return fail(ErrorCode::UnsupportedVersion, l.where,
                "payload version " + std::to_string(l.info->record.payload_major) + "." +
                    std::to_string(l.info->record.payload_minor) + " is not readable (major " +
                    std::to_string(expected_payload_major(type)) + ")");
  return l;
}

// The baseline sections cover the same faces, atlas and sampling grid as
// the file's other sections.
Status cross_check_baselines(const ContainerView& c, const std::string& name) {
  uint64_t grid_points = 1;
  // Up to 6 axes of 65536 values could overflow 64 bits: saturate, since the
  // sections hold at most 65536 views anyway.
  for (const SamplingAxis& a : c.metadata.sampling_axes)
    grid_points = std::min<uint64_t>(grid_points * a.values.size(), uint64_t{1} << 32);
  if ((c.eigen_texture || c.jpeg2000) && c.atlas.mixed_sizes())
    return fail(ErrorCode::Unsupported, name, "the eigen-texture and jpeg2000 sections need one patch size for all faces");
  if (c.eigen_texture) {
    const EigenTextureParams& e = *c.eigen_texture;
    if (e.face_count != c.mesh.face_count() || e.patch_size != c.atlas.patch_size || e.views != grid_points ||
        e.mean_width != c.atlas.width || e.mean_height != c.atlas.height)
      return fail(ErrorCode::InvalidData, name, "eigen-texture section (" + std::to_string(e.face_count) + " faces, m = " +
                                                    std::to_string(e.patch_size) + ", " + std::to_string(e.views) +
                                                    " views) does not match the mesh, atlas and sampling grid");
  }
  if (c.jpeg2000) {
    const Jpeg2000Params& j = *c.jpeg2000;
    if (j.width != c.atlas.width || j.height != c.atlas.height || j.codestreams.size() != grid_points)
      return fail(ErrorCode::InvalidData, name, "jpeg2000 section (" + std::to_string(j.codestreams.size()) + " views of " +
                                                    std::to_string(j.width) + "x" + std::to_string(j.height) +
                                                    ") does not match the atlas and sampling grid");
  }
  return ok_status();
}

// Mixed sides: a face's block is its own side's transform inside the
// section's largest-side index layout, so its entries must lie in the
// face's m x m corner, and a padded spatial axis could not shrink with m.
Status cross_check_mixed_blocks(const ContainerView& c, const std::string& name) {
  const CoefficientsView& k = *c.coefficients;
  if (k.axes()[0].length != c.atlas.patch_size || k.axes()[1].length != c.atlas.patch_size)
    return fail(ErrorCode::InvalidData, name, "mixed patch sizes need unpadded spatial coefficient axes");
  for (size_t b = 0; b < k.block_count(); ++b) {
    const BlockInfo info = k.block(b);
    const uint32_t m = c.atlas.side(info.face);  // face < faces: checked above
    for (uint64_t e = info.first_entry; e < info.first_entry + info.entry_count; ++e) {
      const UnpackedIndex u = unpack_index(k.index_layout(), k.entry_index(e));
      if (u.x >= m || u.y >= m)
        return fail(ErrorCode::OutOfBounds, name, "coefficient block " + std::to_string(b) + " of face " +
                                                      std::to_string(info.face) + " has an entry at (" +
                                                      std::to_string(u.x) + ", " + std::to_string(u.y) +
                                                      "), outside its " + std::to_string(m) + "x" +
                                                      std::to_string(m) + " patch");
    }
  }
  return ok_status();
}

Status cross_check(const ContainerView& c, const std::string& name) {
  const uint32_t faces = c.mesh.face_count();
  if (c.atlas.face_count() != faces)
    return fail(ErrorCode::InvalidData, name, "atlas has " + std::to_string(c.atlas.face_count()) +
                                                  " patches but the mesh has " + std::to_string(faces) + " faces");
  if (c.diffuse && c.diffuse->codec != DiffuseCodec::Coded &&
      (c.diffuse->width != c.atlas.width || c.diffuse->height != c.atlas.height))
    return fail(ErrorCode::InvalidData, name, "diffuse albedo is " + std::to_string(c.diffuse->width) + "x" +
                                                  std::to_string(c.diffuse->height) + " but the atlas is " +
                                                  std::to_string(c.atlas.width) + "x" + std::to_string(c.atlas.height));
  WTEX_TRY(cross_check_baselines(c, name));
  if (!c.coefficients) return ok_status();
  const CoefficientsView& k = *c.coefficients;
  const auto& axes = k.axes();
  if (axes[0].original_length != c.atlas.patch_size || axes[1].original_length != c.atlas.patch_size)
    return fail(ErrorCode::InvalidData, name, "coefficient blocks are " + std::to_string(axes[0].original_length) +
                                                  "x" + std::to_string(axes[1].original_length) +
                                                  " texels but atlas patches are " +
                                                  std::to_string(c.atlas.patch_size));
  if (c.metadata.sampling_axes.size() != axes.size() - 2)
    return fail(ErrorCode::InvalidData, name, "metadata lists " + std::to_string(c.metadata.sampling_axes.size()) +
                                                  " sampling axes but coefficient blocks have " +
                                                  std::to_string(axes.size() - 2));
  for (size_t i = 2; i < axes.size(); ++i) {
    const SamplingAxis& s = c.metadata.sampling_axes[i - 2];
    if (s.values.size() != axes[i].original_length || s.periodic != axes[i].periodic)
      return fail(ErrorCode::InvalidData, name, "sampling axis '" + s.name + "' (" + std::to_string(s.values.size()) +
                                                    " values) does not match coefficient axis " + std::to_string(i) +
                                                    " (" + std::to_string(axes[i].original_length) + " samples)");
  }
  if (c.diffuse && c.diffuse->channels != k.channels())
    return fail(ErrorCode::InvalidData, name, "diffuse and coefficient channel counts differ");
  for (size_t b = 0; b < k.block_count(); ++b) {
    // Blocks are sorted by face, but every one is checked: it is O(blocks).
    if (k.block(b).face >= faces)
      return fail(ErrorCode::OutOfBounds, name, "coefficient block " + std::to_string(b) + " is for face " +
                                                    std::to_string(k.block(b).face) + ", not below the " +
                                                    std::to_string(faces) + " faces of the mesh");
  }
  return c.atlas.mixed_sizes() ? cross_check_mixed_blocks(c, name) : ok_status();
}

template <typename T, typename Parse>
Status parse_into(const ContainerLayout& layout, const std::string& name, SectionType type, bool required,
                  Parse parse, T& out) {
  auto loc = locate(layout, name, type, required);
  if (!loc) return loc.error();
  if (!loc->info) return ok_status();
  auto r = parse(loc->info->payload, loc->where);
  if (!r) return r.error();
  out = std::move(r).value();
  return ok_status();
}

// The atlas parser also needs the payload major: 2 adds the size classes.
Status parse_atlas_into(const ContainerLayout& layout, const std::string& name, AtlasLayout& out) {
  auto loc = locate(layout, name, SectionType::AtlasLayout, true);
  if (!loc) return loc.error();
  auto r = parse_atlas(loc->info->payload, loc->where, loc->info->record.payload_major);
  if (!r) return r.error();
  out = std::move(r).value();
  return ok_status();
}

// The metadata parser too: 2 is the coded text.
Status parse_metadata_into(const ContainerLayout& layout, const std::string& name, Metadata& out) {
  auto loc = locate(layout, name, SectionType::Metadata, true);
  if (!loc) return loc.error();
  auto r = parse_metadata(loc->info->payload, loc->where, loc->info->record.payload_major);
  if (!r) return r.error();
  out = std::move(r).value();
  return ok_status();
}

}  // namespace

void Container::AlignedFree::operator()(uint8_t* p) const {
  ::operator delete[](p, std::align_val_t(kDefaultAlignment));
}

Result<ContainerView> parse_container(std::span<const uint8_t> bytes, const std::string& name,
                                      const ParseOptions& options) {
  auto layout = parse_layout(bytes, name, options.checksums);
  if (!layout) return layout.error();
  ContainerView c;
  c.layout = std::move(layout).value();
  WTEX_TRY(parse_metadata_into(c.layout, name, c.metadata));
  WTEX_TRY(parse_into(c.layout, name, SectionType::Mesh, true, parse_mesh, c.mesh));
  WTEX_TRY(parse_atlas_into(c.layout, name, c.atlas));
  WTEX_TRY(parse_into(c.layout, name, SectionType::Diffuse, false, parse_diffuse, c.diffuse));
  WTEX_TRY(parse_into(c.layout, name, SectionType::Specular, false, parse_specular, c.specular));
  WTEX_TRY(parse_into(c.layout, name, SectionType::Coefficients, false, parse_coefficients, c.coefficients));
  WTEX_TRY(parse_into(c.layout, name, SectionType::EigenTexture, false, parse_eigen_texture, c.eigen_texture));
  WTEX_TRY(parse_into(c.layout, name, SectionType::Jpeg2000, false, parse_jpeg2000, c.jpeg2000));
  WTEX_TRY(cross_check(c, name));
  return c;
}

namespace {

// One read of the whole file into `out` (which must hold `size` bytes).
Status read_all(const std::filesystem::path& path, uint8_t* out, uint64_t size, int fd) {
  uint64_t done = 0;
  while (done < size) {
    ssize_t n = ::read(fd, out + done, size - done);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) return make_error(ErrorCode::Io, path.string() + ": read failed: " + std::strerror(errno));
    if (n == 0) return make_error(ErrorCode::Io, path.string() + ": file shrank while being read");
    done += static_cast<uint64_t>(n);
  }
  return ok_status();
}

struct Fd {
  int fd = -1;
  ~Fd() {
    if (fd >= 0) ::close(fd);
  }
};

Result<uint64_t> open_for_reading(const std::filesystem::path& path, Fd& fd) {
  fd.fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd.fd < 0) {
    ErrorCode code = errno == ENOENT ? ErrorCode::NotFound : ErrorCode::Io;
    return make_error(code, path.string() + ": cannot open: " + std::strerror(errno));
  }
  struct stat st {};
  if (::fstat(fd.fd, &st) != 0) return make_error(ErrorCode::Io, path.string() + ": cannot stat: " + std::strerror(errno));
  if (!S_ISREG(st.st_mode)) return make_error(ErrorCode::Io, path.string() + ": not a regular file");
  const uint64_t size = static_cast<uint64_t>(st.st_size);
  if (size > limits::kMaxFileBytes)
    return make_error(ErrorCode::LimitExceeded, path.string() + ": file is " + std::to_string(size) +
                                                    " bytes, above the limit of " + std::to_string(limits::kMaxFileBytes));
  return size;
}

}  // namespace

Result<Container> read_container(const std::filesystem::path& path, const ParseOptions& options) {
  Fd fd;
  auto size = open_for_reading(path, fd);
  if (!size) return size.error();
  Container c;
  c.name_ = path.string();
  c.size_ = *size;
  // At least one byte so the pointer is never null, aligned so that the
  // file's aligned sections are aligned in memory too.
  c.data_.reset(static_cast<uint8_t*>(::operator new[](std::max<uint64_t>(*size, 1),
                                                       std::align_val_t(kDefaultAlignment))));
  WTEX_TRY(read_all(path, c.data_.get(), *size, fd.fd));
  auto view = parse_container(c.bytes(), c.name_, options);
  if (!view) return view.error();
  c.view_ = std::move(view).value();
  return c;
}

Result<std::vector<uint8_t>> read_container_bytes(const std::filesystem::path& path) {
  Fd fd;
  auto size = open_for_reading(path, fd);
  if (!size) return size.error();
  std::vector<uint8_t> bytes(*size);
  WTEX_TRY(read_all(path, bytes.data(), *size, fd.fd));
  return bytes;
}

}  // namespace wtex::container
