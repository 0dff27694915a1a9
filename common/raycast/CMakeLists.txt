# Embree ray casting against one triangle mesh: the simulator renders with
# it, the encoder casts its depth maps and shadow rays with it.
find_package(embree 3 REQUIRED)
find_package(glm REQUIRED)
add_library(wtex_raycast STATIC raycaster.cpp)
target_link_libraries(wtex_raycast PUBLIC wtex_core wtex_mesh glm::glm PRIVATE embree)
