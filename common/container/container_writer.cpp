#include "common/container/container_writer.h"

#include <bit>
#include <cstring>

#include "common/container/byte_io.h"
#include "common/container/checksum.h"
#include "common/container/container_reader.h"
#include "common/container/limits.h"
#include "common/core/atomic_file.h"

namespace wtex::container {

namespace {

template <typename T, typename Serialize>
Status add_typed(std::vector<RawSection>& sections, SectionType type, uint16_t major, const T& value,
                 Serialize serialize) {
  auto bytes = serialize(value);
  if (!bytes) return bytes.error();
  sections.push_back(RawSection{static_cast<uint32_t>(type), major, 0, 0, std::move(bytes).value()});
  return ok_status();
}

}  // namespace

Status ContainerWriter::add_metadata(const Metadata& m) {
  return add_typed(sections_, SectionType::Metadata, metadata_payload_major(m), m, serialize_metadata);
}
Status ContainerWriter::add_mesh(const MeshData& m) {
  return add_typed(sections_, SectionType::Mesh, kMeshPayloadMajor, m, serialize_mesh);
}
Status ContainerWriter::add_atlas(const AtlasLayout& a) {
  return add_typed(sections_, SectionType::AtlasLayout, atlas_payload_major(a), a, serialize_atlas);
}
Status ContainerWriter::add_diffuse(const DiffuseParams& d) {
  return add_typed(sections_, SectionType::Diffuse, kDiffusePayloadMajor, d, serialize_diffuse);
}
Status ContainerWriter::add_specular(const SpecularParams& s) {
  return add_typed(sections_, SectionType::Specular, kSpecularPayloadMajor, s, serialize_specular);
}
Status ContainerWriter::add_coefficients(const CoefficientSet& c) {
  return add_typed(sections_, SectionType::Coefficients, kCoefficientsPayloadMajor, c, serialize_coefficients);
}
Status ContainerWriter::add_eigen_texture(const EigenTextureParams& e) {
  return add_typed(sections_, SectionType::EigenTexture, kEigenTexturePayloadMajor, e, serialize_eigen_texture);
}
Status ContainerWriter::add_jpeg2000(const Jpeg2000Params& j) {
  return add_typed(sections_, SectionType::Jpeg2000, kJpeg2000PayloadMajor, j, serialize_jpeg2000);
}
void ContainerWriter::add_raw(RawSection section) { sections_.push_back(std::move(section)); }

Result<ContainerWriter::Plan> ContainerWriter::plan() const {
  if (alignment_ < limits::kMinAlignment || alignment_ > limits::kMaxAlignment || !std::has_single_bit(alignment_))
    return make_error(ErrorCode::InvalidArgument, "container alignment " + std::to_string(alignment_) +
                                                      " is not a power of two in 64..65536");
  if (sections_.size() > limits::kMaxSections)
    return make_error(ErrorCode::LimitExceeded, "more than " + std::to_string(limits::kMaxSections) + " sections");
  Plan p;
  FileHeader& h = p.header;
  std::memcpy(h.magic, kMagic, sizeof(kMagic));
  h.major = kMajorVersion;
  h.minor = kMinorVersion;
  h.header_size = sizeof(FileHeader);
  h.section_record_size = sizeof(SectionRecord);
  h.section_count = static_cast<uint32_t>(sections_.size());
  h.alignment = alignment_;
  h.section_table_offset = sizeof(FileHeader);
  uint64_t cursor = h.section_table_offset + uint64_t{h.section_count} * sizeof(SectionRecord);
  for (const RawSection& s : sections_) {
    SectionRecord r{};
    r.type = s.type;
    r.payload_major = s.payload_major;
    r.payload_minor = s.payload_minor;
    r.flags = s.flags;
    r.offset = align_up(cursor, alignment_);
    r.size = s.payload.size();
    r.checksum = checksum64(s.payload);
    cursor = r.offset + r.size;
    p.records.push_back(r);
  }
  h.file_size = cursor;
  h.table_checksum = checksum64(std::span(reinterpret_cast<const uint8_t*>(p.records.data()),
                                          p.records.size() * sizeof(SectionRecord)));
  h.header_checksum = 0;
  h.header_checksum = checksum64(std::span(reinterpret_cast<const uint8_t*>(&h), sizeof(FileHeader)));
  return p;
}

Result<std::vector<uint8_t>> ContainerWriter::build() const {
  auto p = plan();
  if (!p) return p.error();
  std::vector<uint8_t> out(p->header.file_size, 0);
  std::memcpy(out.data(), &p->header, sizeof(FileHeader));
  if (!p->records.empty())
    std::memcpy(out.data() + p->header.section_table_offset, p->records.data(), p->records.size() * sizeof(SectionRecord));
  for (size_t i = 0; i < sections_.size(); ++i)
    if (!sections_[i].payload.empty())
      std::memcpy(out.data() + p->records[i].offset, sections_[i].payload.data(), sections_[i].payload.size());
  return out;
}

Status ContainerWriter::write(const std::filesystem::path& path) const {
  auto p = plan();
  if (!p) return p.error();
  AtomicFileWriter w(path);
  WTEX_TRY(w.open());
  WTEX_TRY(w.write(&p->header, sizeof(FileHeader)));
  if (!p->records.empty()) WTEX_TRY(w.write(p->records.data(), p->records.size() * sizeof(SectionRecord)));
  for (size_t i = 0; i < sections_.size(); ++i) {
    WTEX_TRY(w.pad_to(alignment_));
    if (w.position() != p->records[i].offset)
      return make_error(ErrorCode::Io, path.string() + ": writer position does not match the planned layout");
    WTEX_TRY(w.write(sections_[i].payload.data(), sections_[i].payload.size()));
  }
  return w.commit();
}

Result<ContainerWriter> make_writer(const ContainerContents& c) {
  ContainerWriter w;
  WTEX_TRY(w.add_metadata(c.metadata));
  WTEX_TRY(w.add_mesh(c.mesh));
  WTEX_TRY(w.add_atlas(c.atlas));
  if (c.diffuse) WTEX_TRY(w.add_diffuse(*c.diffuse));
  if (c.specular) WTEX_TRY(w.add_specular(*c.specular));
  if (c.coefficients) WTEX_TRY(w.add_coefficients(*c.coefficients));
  if (c.eigen_texture) WTEX_TRY(w.add_eigen_texture(*c.eigen_texture));
  if (c.jpeg2000) WTEX_TRY(w.add_jpeg2000(*c.jpeg2000));
  return w;
}

Status write_container(const std::filesystem::path& path, const ContainerContents& contents) {
  auto w = make_writer(contents);
  if (!w) return w.error();
  auto bytes = w->build();
  if (!bytes) return bytes.error();
  // Each section was validated on its own; parsing the whole file also checks
  // what ties sections together (face counts, shapes) before the disk is touched.
  auto check = parse_container(*bytes, path.string() + " (before writing)");
  if (!check) return check.error();
  return write_file_atomic(path, bytes->data(), bytes->size());
}

}  // namespace wtex::container
