# Stability suite, BRDF part (docs/stability.md): common/brdf on hard cases
# against a double-precision reference, and shaders/brdf.glsl on lavapipe
# (validation on) against common/brdf through its own probe shader.
set(stability_probe_src ${PROJECT_SOURCE_DIR}/shaders/brdf_stability_probe.comp)
set(stability_probe_dir ${CMAKE_CURRENT_BINARY_DIR}/generated/wtex_shaders)
set(stability_probe_header ${stability_probe_dir}/brdf_stability_probe_comp.h)
file(MAKE_DIRECTORY ${stability_probe_dir})
add_custom_command(
  OUTPUT ${stability_probe_header}
  COMMAND ${WTEX_GLSLANG} -V --target-env vulkan1.1 --vn brdf_stability_probe_comp -o ${stability_probe_header}
          ${stability_probe_src}
  DEPENDS ${stability_probe_src} ${PROJECT_SOURCE_DIR}/shaders/brdf.glsl ${PROJECT_SOURCE_DIR}/shaders/brdf_constants.h
  COMMENT "glslangValidator brdf_stability_probe.comp"
  VERBATIM)
add_custom_target(stability_probe_shader DEPENDS ${stability_probe_header})

wtex_add_test(test_stability_brdf
  SOURCES brdf_cases.cpp brdf_cpu_stability_test.cpp brdf_glsl_stability_test.cpp lavapipe_probe.cpp
  LIBS wtex_runtime)
add_dependencies(test_stability_brdf stability_probe_shader)
target_include_directories(test_stability_brdf PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
# The glslangValidator header uses uint32_t without including <cstdint>.
target_compile_options(test_stability_brdf PRIVATE -include cstdint)
