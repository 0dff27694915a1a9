# Fault injection for the Vulkan runtime: a test-only layer
# (VK_LAYER_WTEX_fault_injection, fault_layer.cpp) that the loader puts between
# the program and the validation layer, and tests that drive wtex-view and the
# library through it (docs/security.md, "Runtime (Vulkan)").
add_library(VkLayer_wtex_fault MODULE fault_layer.cpp)
# Headers only: a layer must not link the loader it is loaded by.
find_package(Vulkan REQUIRED)
target_link_libraries(VkLayer_wtex_fault PRIVATE Vulkan::Headers)
# Only the loader's entry points leave the .so.
set_target_properties(VkLayer_wtex_fault PROPERTIES CXX_VISIBILITY_PRESET hidden)
set(wtex_fault_layer_dir ${CMAKE_CURRENT_BINARY_DIR}/layer)
file(GENERATE OUTPUT ${wtex_fault_layer_dir}/VkLayer_wtex_fault.json CONTENT [[{
  "file_format_version": "1.1.2",
  "layer": {
    "name": "VK_LAYER_WTEX_fault_injection",
    "type": "GLOBAL",
    "library_path": "$<TARGET_FILE:VkLayer_wtex_fault>",
    "api_version": "1.3.239",
    "implementation_version": "1",
    "description": "wavetex test layer: fails one chosen Vulkan call (tests/runtime/faults)"
  }
}
]])

wtex_add_test(test_runtime_faults
  SOURCES fault_injection_test.cpp window_fault_test.cpp fault_env.cpp ../headless/runtime_test_util.cpp
          ../window/xvfb_run.cpp
  LIBS wtex_runtime)
target_compile_definitions(test_runtime_faults PRIVATE WTEX_FAULT_LAYER_DIR="${wtex_fault_layer_dir}")
add_dependencies(test_runtime_faults VkLayer_wtex_fault wtex-view wtex-simulate wtex-encode)
