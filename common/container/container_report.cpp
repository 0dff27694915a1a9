#include "common/container/container_report.h"

#include <map>

#include <cstdio>
#include <cstdlib>
#include <sstream>

namespace wtex::container {

namespace {

using nlohmann::json;

std::string hex64(uint64_t v) {
  char buf[19];
  std::snprintf(buf, sizeof(buf), "0x%016llx", static_cast<unsigned long long>(v));
  return buf;
}

// Floats as the shortest decimal that reads back to the same float, not the
// 17-digit double they widen to.
double tidy(float v) {
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%.9g", static_cast<double>(v));
  for (int digits = 1; digits <= 9; ++digits) {
    std::snprintf(buf, sizeof(buf), "%.*g", digits, static_cast<double>(v));
    if (std::strtof(buf, nullptr) == v) break;
  }
  return std::strtod(buf, nullptr);
}

std::string version(uint32_t major, uint32_t minor) { return std::to_string(major) + "." + std::to_string(minor); }

json describe_header(const FileHeader& h) {
  return {{"version", version(h.major, h.minor)}, {"flags", h.flags},          {"header_size", h.header_size},
          {"alignment", h.alignment},          {"file_size", h.file_size},   {"section_count", h.section_count},
          {"section_table_offset", h.section_table_offset}};
}

json describe_sections(const ContainerLayout& layout) {
  json out = json::array();
  for (size_t i = 0; i < layout.sections.size(); ++i) {
    const SectionInfo& s = layout.sections[i];
    json j = {{"index", i},
              {"type", section_type_name(s.record.type)},
              {"type_id", s.record.type},
              {"payload_version", version(s.record.payload_major, s.record.payload_minor)},
              {"offset", s.record.offset},
              {"size", s.record.size},
              {"checksum", hex64(s.record.checksum)},
              {"flags", s.record.flags}};
    j["checksum_ok"] = s.checksum_checked ? json(s.checksum_ok) : json(nullptr);
    out.push_back(std::move(j));
  }
  return out;
}

json describe_summary(const ContainerView& v) {
  json s;
  json axes = json::array();
  for (const SamplingAxis& a : v.metadata.sampling_axes)
    axes.push_back({{"name", a.name}, {"samples", a.values.size()}, {"periodic", a.periodic}, {"units", a.units}});
  s["metadata"] = {{"method", v.metadata.method}, {"sampling_axes", axes}};
  s["mesh"] = {{"vertices", v.mesh.vertex_count},
               {"faces", v.mesh.face_count()},
               {"normals", !v.mesh.normals.empty()},
               {"corner_uvs", !v.mesh.corner_uvs.empty()}};
  uint64_t unobserved = 0;
  for (uint32_t f : v.atlas.face_flags) unobserved += (f & kFaceUnobserved) ? 1 : 0;
  s["atlas"] = {{"patch_size", v.atlas.patch_size},
                {"width", v.atlas.width},
                {"height", v.atlas.height},
                {"faces", v.atlas.face_count()},
                {"unobserved_faces", unobserved}};
  if (v.atlas.mixed_sizes()) {  // §2.3.1: [{side, faces}] by ascending side
    std::map<uint32_t, uint64_t> count;
    for (size_t f = 0; f < v.atlas.face_count(); ++f) ++count[v.atlas.side(f)];
    json per_side = json::array();
    for (const auto& [side, n] : count) per_side.push_back({{"side", side}, {"faces", n}});
    s["atlas"]["faces_per_side"] = per_side;
  }
  if (v.diffuse)
    s["diffuse"] = {{"codec", diffuse_codec_name(v.diffuse->codec)},
                    {"width", v.diffuse->width},
                    {"height", v.diffuse->height},
                    {"channels", v.diffuse->channels}};
  if (v.specular) {
    json ks = json::array();
    for (uint32_t c = 0; c < v.specular->channels; ++c) ks.push_back(tidy(v.specular->ks_value(c)));
    s["specular"] = {{"model", specular_model_name(v.specular->model)},
                     {"codec", specular_codec_name(v.specular->codec)},
                     {"ks", ks},
                     {"sigma", tidy(v.specular->sigma)}};
  }
  if (v.coefficients) {
    const CoefficientsView& c = *v.coefficients;
    json shape = json::array();
    json levels = json::array();
    for (const CoefficientAxis& a : c.axes()) {
      shape.push_back(a.length);
      levels.push_back(a.levels);
    }
    s["coefficients"] = {{"encoding", entry_encoding_name(c.encoding())},
                         {"channels", c.channels()},
                         {"rank", c.axes().size()},
                         {"shape", shape},
                         {"levels", levels},
                         {"decomposition", block_decomposition_name(c.decomposition())},
                         {"blocks", c.block_count()},
                         {"entries", c.entry_count()},
                         {"entry_bytes", c.entry_bytes().size()},  // as decoded (expanded for compact)
                         {"stored_bytes", c.stored_bytes()}};
  }
  return s;
}

}  // namespace

json describe_container(const std::string& name, const ContainerLayout* layout, const ContainerView* view,
                        const Error* error) {
  json r;
  r["file"] = name;
  r["ok"] = error == nullptr;
  r["header"] = layout ? describe_header(layout->header) : json(nullptr);
  r["sections"] = layout ? describe_sections(*layout) : json::array();
  r["summary"] = view ? describe_summary(*view) : json(nullptr);
  r["error"] = error ? json{{"code", error_code_name(error->code())}, {"message", error->message()}} : json(nullptr);
  return r;
}

std::string format_report_text(const json& r) {
  std::ostringstream o;
  o << r["file"].get<std::string>() << ":";
  if (!r["header"].is_null()) {
    const json& h = r["header"];
    o << " .wtex " << h["version"].get<std::string>() << ", " << h["file_size"] << " bytes, " << h["section_count"]
      << " sections, alignment " << h["alignment"] << ", flags " << h["flags"];
  }
  o << "\n";
  if (!r["sections"].empty()) {
    char line[160];
    std::snprintf(line, sizeof(line), "  %-3s %-13s %-7s %12s %12s  %-18s %s\n", "#", "type", "version", "offset",
                  "size", "checksum", "status");
    o << line;
    for (const json& s : r["sections"]) {
      const json& ok = s["checksum_ok"];
      const char* status = ok.is_null() ? "unchecked" : (ok.get<bool>() ? "OK" : "bad");
      std::snprintf(line, sizeof(line), "  %-3llu %-13s %-7s %12llu %12llu  %-18s %s\n",
                    static_cast<unsigned long long>(s["index"].get<uint64_t>()), s["type"].get<std::string>().c_str(),
                    s["payload_version"].get<std::string>().c_str(),
                    static_cast<unsigned long long>(s["offset"].get<uint64_t>()),
                    static_cast<unsigned long long>(s["size"].get<uint64_t>()), s["checksum"].get<std::string>().c_str(),
                    status);
      o << line;
    }
  }
  if (!r["summary"].is_null()) {
    const json& s = r["summary"];
    const json& m = s["metadata"];
    o << "metadata: method " << m["method"].get<std::string>() << ", sampling axes:";
    if (m["sampling_axes"].empty()) o << " none";
    for (const json& a : m["sampling_axes"])
      o << " " << a["name"].get<std::string>() << " (" << a["samples"] << (a["periodic"].get<bool>() ? ", periodic" : "")
        << (a["units"].get<std::string>().empty() ? "" : ", " + a["units"].get<std::string>()) << ")";
    o << "\n";
    const json& me = s["mesh"];
    o << "mesh: " << me["vertices"] << " vertices, " << me["faces"] << " faces, normals "
      << (me["normals"].get<bool>() ? "yes" : "no") << ", corner UVs " << (me["corner_uvs"].get<bool>() ? "yes" : "no")
      << "\n";
    const json& a = s["atlas"];
    o << "atlas: " << a["width"] << "x" << a["height"] << " texels, patch " << a["patch_size"] << ", " << a["faces"]
      << " faces (" << a["unobserved_faces"] << " unobserved)\n";
    if (a.contains("faces_per_side")) {
      o << "atlas patch sides (largest " << a["patch_size"] << "):";
      for (const json& e : a["faces_per_side"]) o << " " << e["side"] << ": " << e["faces"] << " faces;";
      o << "\n";
    }
    if (s.contains("diffuse")) {
      const json& d = s["diffuse"];
      o << "diffuse: " << d["codec"].get<std::string>() << ", " << d["width"] << "x" << d["height"] << "x"
        << d["channels"] << "\n";
    }
    if (s.contains("specular")) {
      const json& sp = s["specular"];
      o << "specular: " << sp["model"].get<std::string>() << ", codec " << sp["codec"].get<std::string>() << ", K_s "
        << sp["ks"].dump() << ", sigma " << sp["sigma"] << "\n";
    }
    if (s.contains("coefficients")) {
      const json& c = s["coefficients"];
      o << "coefficients: " << c["encoding"].get<std::string>() << ", shape " << c["shape"].dump() << ", levels "
        << c["levels"].dump() << " (" << c["decomposition"].get<std::string>() << "), " << c["blocks"] << " blocks, " << c["entries"] << " entries, " << c["entry_bytes"]
        << " entry bytes\n";
    }
  }
  return o.str();
}

}  // namespace wtex::container
