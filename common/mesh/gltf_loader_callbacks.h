// tinygltf loader callbacks used by load_gltf: file-system access confined
// to the asset's folder, and image capture (encoded bytes, bounds-checked).
// Private to wtex_mesh; only common/mesh includes <tiny_gltf.h>.
#pragma once

#include <tiny_gltf.h>

#include <cstdint>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace wtex::gltf_detail {

// tinygltf resolves every external URI through these callbacks. They refuse
// paths outside the asset's folder (after resolving "..", symlinks) and
// files above the size cap, and remember why, so the error can say so.
struct FsGuard {
  std::filesystem::path root;  // canonical asset folder
  uint64_t max_bytes = 0;
  std::string violation;  // first URI that escaped the folder
  std::string missing;    // first URI inside the folder that does not exist
};

// Callbacks for tinygltf::FsCallbacks with user_data = FsGuard*.
bool guard_file_exists(const std::string& path, void* user);
std::string guard_expand_path(const std::string& path, void* user);
bool guard_read_file(std::vector<unsigned char>* out, std::string* err, const std::string& path,
                     void* user);
bool guard_write_file(std::string* err, const std::string& path,
                      const std::vector<unsigned char>& contents, void* user);

// Instead of decoding with tinygltf's stb_image, keep each image's encoded
// bytes; only the base-colour texture is decoded later, with our PNG reader.
struct ImageCapture {
  const tinygltf::Model* model = nullptr;  // the model being parsed
  std::map<int, std::vector<unsigned char>> encoded;
  std::string error;
};

// tinygltf::LoadImageDataFunction with user_pointer = ImageCapture*.
bool capture_image(tinygltf::Image* image, const int index, std::string* err, std::string* warn,
                   int req_width, int req_height, const unsigned char* bytes, int size, void* user);

}  // namespace wtex::gltf_detail
