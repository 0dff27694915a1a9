# wtex-export: a container's fitted model as glTF 2.0 (docs/export.md). No
# Vulkan: the residual of --view is decoded on the CPU.
find_package(glm REQUIRED)

add_library(wtex_export STATIC
  pbr_mapping.cpp
  atlas_mesh.cpp
  atlas_images.cpp
  export_model.cpp
  gltf_document.cpp
  gltf_file.cpp
  texture_files.cpp
)
target_link_libraries(wtex_export PUBLIC wtex_runtime_cpu wtex_container wtex_decode wtex_mesh wtex_image wtex_core
                                         glm::glm nlohmann_json::nlohmann_json)

add_executable(wtex-export wtex_export_main.cpp)
target_link_libraries(wtex-export PRIVATE wtex_export wtex_cli CLI11::CLI11)
