# Mesh type and the one validating glTF 2.0 adapter (tinygltf).
find_package(TinyGLTF REQUIRED)
find_package(glm REQUIRED)

add_library(wtex_mesh STATIC
  mesh.cpp
  gltf_loader_callbacks.cpp
  gltf_accessors.cpp
  gltf_io.cpp
  gltf_write.cpp
)
target_link_libraries(wtex_mesh
  PUBLIC wtex_core wtex_image glm::glm
  PRIVATE TinyGLTF::TinyGLTF nlohmann_json::nlohmann_json)
