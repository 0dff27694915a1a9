// Fuzz target: session.json (common/session/session_io.h). Each input is
// written as session.json into a valid template session folder
// (session_template.h) and loaded with load_session, so mutated JSON reaches
// the schema, range, grid and file checks against real files. An accepted
// session is then used as the encoder would: its mesh, first image, first
// noise-free image and albedo are loaded, each of which may fail only with a
// named error.
#include <cstddef>
#include <cstdint>

#include "common/session/session_io.h"
#include "fuzz_support.h"
#include "session_template.h"

namespace {

const std::filesystem::path& session_dir() {
  static const std::filesystem::path dir = [] {
    const auto d = wtex_fuzz::scratch_dir("wtex_fuzz_session") / "session";
    wtex_fuzz::require(wtex_fuzz::write_template_session(d), "cannot write the template session");
    return d;
  }();
  return dir;
}

template <typename R>
void named_or_ok(const R& r, const std::string& name) {
  if (!r.ok()) wtex_fuzz::require_names(r.error().message(), name);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const auto& dir = session_dir();
  const auto json = dir / wtex::kSessionFileName;
  wtex_fuzz::write_bytes(json, data, size);
  auto session = wtex::load_session(dir);
  if (!session.ok()) {
    wtex_fuzz::require_names(session.error().message(), dir.string());
    return 0;
  }
  if (!session->mesh_file.empty()) named_or_ok(wtex::load_session_mesh(*session), json.string());
  if (!session->images.empty()) {
    named_or_ok(wtex::load_session_image(*session, 0), json.string());
    if (session->ground_truth && !session->ground_truth->noise_free_images.empty())
      named_or_ok(wtex::load_session_noise_free_image(*session, 0), json.string());
  }
  if (session->ground_truth && !session->ground_truth->albedo_file.empty())
    named_or_ok(wtex::load_session_albedo(*session), json.string());
  return 0;
}
