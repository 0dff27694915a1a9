# Runtime tests. The Vulkan ones select lavapipe themselves (VK_DRIVER_FILES,
# set in code before the instance exists, unless the environment already
# names a driver) and run with validation on.
wtex_add_test(test_view_interpolation
  SOURCES view_interpolation_test.cpp synthesis_table_test.cpp sample_synthesis_test.cpp entry_chunks_test.cpp
          screen_rect_test.cpp atlas_slots_test.cpp axis_point_test.cpp
          frame_governor_test.cpp
  LIBS wtex_runtime_cpu)

wtex_add_test(test_runtime_vulkan
  SOURCES runtime_test_util.cpp device_selection_test.cpp brdf_glsl_test.cpp decode_agreement_test.cpp
          render_agreement_test.cpp eval_agreement_test.cpp cli_test.cpp fp16_decode_test.cpp
          debug_names_test.cpp point_decode_test.cpp relight_test.cpp
          axis_cli_test.cpp texel_view_test.cpp mixed_side_decode_gpu_test.cpp
          mixed_side_render_test.cpp frustum_culling_test.cpp
          mesh_split_test.cpp
  LIBS wtex_runtime)
# The tests make their container with the real tools and drive the real binary.
add_dependencies(test_runtime_vulkan wtex-view wtex-simulate wtex-encode wtex-eval)
# brdf_glsl_test.cpp runs the runtime's generated probe shader header.
target_include_directories(test_runtime_vulkan PRIVATE ${PROJECT_BINARY_DIR}/runtime/generated)
