#include "common/mesh/gltf_loader_callbacks.h"

#include <system_error>

#include "common/core/atomic_file.h"

namespace wtex::gltf_detail {

namespace fs = std::filesystem;

namespace {

bool inside_root(const FsGuard& guard, const std::string& path) {
  std::error_code ec;
  const fs::path resolved = fs::weakly_canonical(fs::path(path), ec);
  if (ec) return false;
  const fs::path rel = resolved.lexically_relative(guard.root);
  return !rel.empty() && *rel.begin() != ".." && !rel.is_absolute();
}

}  // namespace

// tinygltf probes each URI under the asset folder and then under the
// current directory ("."). Probes outside the folder always fail; one that
// would have found a file there is an escape attempt and is remembered (the
// first only). A missing file inside the folder is remembered too.
bool guard_file_exists(const std::string& path, void* user) {
  auto* guard = static_cast<FsGuard*>(user);
  std::error_code ec;
  const bool exists = fs::is_regular_file(path, ec);
  if (!inside_root(*guard, path)) {
    if (exists && guard->violation.empty())
      guard->violation = "URI '" + path + "' resolves outside the asset folder " + guard->root.string();
    return false;
  }
  if (!exists && guard->missing.empty()) guard->missing = path;
  return exists;
}

std::string guard_expand_path(const std::string& path, void*) {
  // No '~' or environment expansion: a URI means exactly what it says.
  return path;
}

bool guard_read_file(std::vector<unsigned char>* out, std::string* err, const std::string& path,
                     void* user) {
  auto* guard = static_cast<FsGuard*>(user);
  if (!inside_root(*guard, path)) {
    if (guard->violation.empty())
      guard->violation = "URI '" + path + "' resolves outside the asset folder " + guard->root.string();
    if (err) *err += guard->violation + "\n";
    return false;
  }
  auto bytes = read_file(path, guard->max_bytes);
  if (!bytes) {
    guard->violation = bytes.error().message();
    if (err) *err += guard->violation + "\n";
    return false;
  }
  out->assign(bytes->begin(), bytes->end());
  return true;
}

bool guard_write_file(std::string* err, const std::string& path, const std::vector<unsigned char>&,
                      void*) {
  if (err) *err += "writing '" + path + "' refused: the reader never writes files\n";
  return false;
}



bool capture_image(tinygltf::Image* image, const int index, std::string* err, std::string*, int,
                   int, const unsigned char* bytes, int size, void* user) {
  auto* cap = static_cast<ImageCapture*>(user);
  if (size <= 0 || bytes == nullptr) {
    cap->error = "image[" + std::to_string(index) + "] is empty";
    if (err) *err += cap->error + "\n";
    return false;
  }
  if (image->bufferView >= 0) {
    // tinygltf hands us &buffer.data[view.byteOffset] with view.byteLength
    // without checking that they lie inside the buffer: check here.
    const auto& views = cap->model->bufferViews;
    const size_t v = static_cast<size_t>(image->bufferView);
    bool ok = v < views.size() && views[v].buffer >= 0 &&
              static_cast<size_t>(views[v].buffer) < cap->model->buffers.size();
    if (ok) {
      const auto& data = cap->model->buffers[static_cast<size_t>(views[v].buffer)].data;
      const auto begin = reinterpret_cast<uintptr_t>(data.data());
      const auto p = reinterpret_cast<uintptr_t>(bytes);
      ok = p >= begin && p <= begin + data.size() &&
           static_cast<size_t>(size) <= begin + data.size() - p;
    }
    if (!ok) {
      cap->error = "image[" + std::to_string(index) + "] bufferView lies outside its buffer";
      if (err) *err += cap->error + "\n";
      return false;
    }
  }
  cap->encoded[index].assign(bytes, bytes + size);
  image->width = image->height = -1;  // not decoded by tinygltf
  return true;
}

}  // namespace wtex::gltf_detail
