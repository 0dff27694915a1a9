# BRDF formulas shared by the simulator, the fitter and (mirrored in GLSL) the
# runtime. Plain float math on glm::vec3; no virtual dispatch.
find_package(glm REQUIRED)

add_library(wtex_brdf STATIC
  angles.cpp
  lambert.cpp
  oren_nayar.cpp
  fresnel.cpp
  geometric_attenuation.cpp
  torrance_sparrow.cpp
  ward.cpp
)
target_link_libraries(wtex_brdf PUBLIC glm::glm)
# It links no wtex_core, so it carries the project-rooted includes itself.
target_include_directories(wtex_brdf PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>)
