# The capture simulator, a capture source beside capture/ (docs/scene.md):
# library (tested directly) + the wtex-simulate tool. Offline, no Vulkan.
find_package(glm REQUIRED)

add_library(wtex_simulate STATIC
  scene_parse.cpp
  rig_parse.cpp
  dome.cpp
  primitives.cpp
  mesh_subdivision.cpp
  patterns.cpp
  surface.cpp
  shading.cpp
  camera_rig.cpp
  image_renderer.cpp
  sensor.cpp
  texel_renderer.cpp
  stats.cpp
  progress.cpp
  ground_truth.cpp
  simulate.cpp
)
target_link_libraries(wtex_simulate
  PUBLIC wtex_core wtex_cli wtex_json wtex_brdf wtex_image wtex_mesh wtex_raycast wtex_session wtex_tensor glm::glm
         nlohmann_json::nlohmann_json)

add_executable(wtex-simulate main.cpp)
target_link_libraries(wtex-simulate PRIVATE wtex_simulate wtex_cli)
