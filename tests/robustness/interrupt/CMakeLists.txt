# Interrupted and failing writes (kill_test.cpp): a preload shim stops the
# real tools at chosen points of their crash-safe writes. The shim carries
# no sanitizer flags (it is preloaded ahead of the sanitizer runtime).
# Host memory running out under ulimit -v (out_of_memory_test.cpp; skipped
# under ASan, which cannot start under an address-space limit).
add_library(wtex_stop_shim SHARED stop_shim.c)
set_property(TARGET wtex_stop_shim PROPERTY COMPILE_OPTIONS "")
set_property(TARGET wtex_stop_shim PROPERTY LINK_OPTIONS "")
target_link_libraries(wtex_stop_shim PRIVATE ${CMAKE_DL_LIBS})

wtex_add_test(test_robustness_interrupt SOURCES kill_test.cpp out_of_memory_test.cpp signal_test.cpp
  LIBS wtex_container wtex_session nlohmann_json::nlohmann_json)
target_compile_definitions(test_robustness_interrupt PRIVATE WTEX_STOP_SHIM="$<TARGET_FILE:wtex_stop_shim>")
add_dependencies(test_robustness_interrupt wtex_stop_shim wtex-encode wtex-simulate)
