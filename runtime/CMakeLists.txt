# wtex-view: the Vulkan runtime (headless and in a window) and its library.
find_package(Vulkan REQUIRED)
find_package(glm REQUIRED)
find_program(WTEX_GLSLANG glslangValidator REQUIRED)

# GLSL -> SPIR-V at build time, embedded as uint32_t arrays in generated
# headers (never committed): shaders/x.comp -> wtex_shaders/x_comp.h.
set(wtex_shader_dir ${PROJECT_SOURCE_DIR}/shaders)
set(wtex_shader_out ${CMAKE_CURRENT_BINARY_DIR}/generated/wtex_shaders)
file(MAKE_DIRECTORY ${wtex_shader_out})
set(wtex_shader_headers)
# What the shaders include: written once for C++ and GLSL.
set(wtex_shader_headers_in ${wtex_shader_dir}/runtime_layout.h ${wtex_shader_dir}/decode_layout.h
    ${wtex_shader_dir}/brdf_constants.h ${wtex_shader_dir}/brdf.glsl)
foreach(src residual_decode.comp patch_decode.comp mesh.vert shade.frag brdf_probe.comp)
  string(REPLACE "." "_" var ${src})
  set(header ${wtex_shader_out}/${var}.h)
  add_custom_command(
    OUTPUT ${header}
    COMMAND ${WTEX_GLSLANG} -V --target-env vulkan1.1 --vn ${var} -o ${header} ${wtex_shader_dir}/${src}
    DEPENDS ${wtex_shader_dir}/${src} ${wtex_shader_headers_in}
    COMMENT "glslangValidator ${src}"
    VERBATIM)
  list(APPEND wtex_shader_headers ${header})
endforeach()
# Unrolled variants of the separable patch decode for common block shapes
# (m, levels x, levels y, filter taps): generated .comp, then SPIR-V like the
# others; shaders/patch_decode.comp explains why (registers vs scratch).
foreach(cfg "8;3;3;4" "16;3;3;4")
  list(GET cfg 0 m)
  list(GET cfg 1 lx)
  list(GET cfg 2 ly)
  list(GET cfg 3 taps)
  set(var patch_decode_m${m}_l${lx}${ly}_t${taps}_comp)
  set(gen ${CMAKE_CURRENT_BINARY_DIR}/generated/${var}.comp)
  set(header ${wtex_shader_out}/${var}.h)
  add_custom_command(
    OUTPUT ${header}
    COMMAND ${WTEX_SYSTEM_PYTHON} ${wtex_shader_dir}/gen/unroll_patch_decode.py ${wtex_shader_dir}/patch_decode.comp
            ${gen} ${m} ${lx} ${ly} ${taps}
    COMMAND ${WTEX_GLSLANG} -V --target-env vulkan1.1 -I${wtex_shader_dir} --vn ${var} -o ${header} ${gen}
    DEPENDS ${wtex_shader_dir}/patch_decode.comp ${wtex_shader_dir}/gen/unroll_patch_decode.py
            ${wtex_shader_headers_in}
    COMMENT "unrolled patch decode m=${m} levels ${lx},${ly} taps ${taps}"
    VERBATIM)
  list(APPEND wtex_shader_headers ${header})
endforeach()
add_custom_target(wtex_shaders DEPENDS ${wtex_shader_headers})

# Vulkan-free pieces (view setup, synthesis table, CPU reference render):
# usable by tools that must not link Vulkan.
add_library(wtex_runtime_cpu STATIC
  view_setup.cpp
  axis_point.cpp
  axis_sweep.cpp
  frame_governor.cpp
  frame_upscale.cpp
  synthesis_table.cpp
  sample_synthesis.cpp
  patch_culling.cpp
  mesh_chunks.cpp
  entry_chunks.cpp
  screen_rect.cpp
  atlas_slots.cpp
  grouped_entries.cpp
  cpu_reference_renderer.cpp
)
target_link_libraries(wtex_runtime_cpu PUBLIC wtex_decode wtex_container wtex_brdf wtex_image wtex_wavelet wtex_core
                                              glm::glm nlohmann_json::nlohmann_json)

add_library(wtex_runtime STATIC
  vk_context.cpp
  vk_context_external.cpp
  vk_resources.cpp
  pipeline_util.cpp
  gpu_container.cpp
  decode_resources.cpp
  residual_decoder.cpp
  separable_decoder.cpp
  mallat_decoder.cpp
  frame_renderer.cpp
  frame_loop.cpp
  headless_presenter.cpp
  headless_frames.cpp
  viewer.cpp
  viewer_record.cpp
  texel_patch_frame.cpp
  texel_frames.cpp
)
add_dependencies(wtex_runtime wtex_shaders)
# The generated shader headers are the runtime's own (and its tests'): private,
# never part of what an installed target asks its users to include.
target_include_directories(wtex_runtime PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
# -include cstdint: the glslangValidator headers use uint32_t without including it.
# Vulkan structs are written `T x{sType}`: the remaining members are
# value-initialised (zero), which is what -Wmissing-field-initializers flags.
target_compile_options(wtex_runtime PRIVATE -include cstdint)
target_compile_options(wtex_runtime PUBLIC -Wno-missing-field-initializers)
target_link_libraries(wtex_runtime PUBLIC wtex_runtime_cpu Vulkan::Vulkan)

add_executable(wtex-view wtex_view_main.cpp)
target_link_libraries(wtex-view PRIVATE wtex_runtime wtex_cli)
# The window (GLFW, swapchain, ImGui overlay); links itself into wtex-view.
add_subdirectory(window)

# The runtime benchmark program (bench/CMakeLists.txt only adds bench/wavelet
# and bench/container, so it is declared here).
if(WTEX_BUILD_BENCH)
  add_executable(bench_runtime ${PROJECT_SOURCE_DIR}/bench/runtime/bench_runtime.cpp)
  target_link_libraries(bench_runtime PRIVATE wtex_runtime CLI11::CLI11)
  # Variants of the draw side by side in one process: edits copies of
  # shaders/ and compiles them with the same glslangValidator as the build.
  add_executable(bench_draw_variants ${PROJECT_SOURCE_DIR}/bench/runtime/bench_draw_variants.cpp)
  target_link_libraries(bench_draw_variants PRIVATE wtex_runtime CLI11::CLI11)
  target_compile_definitions(bench_draw_variants PRIVATE WTEX_SHADER_DIR="${wtex_shader_dir}"
                                                         WTEX_GLSLANG="${WTEX_GLSLANG}")
endif()
