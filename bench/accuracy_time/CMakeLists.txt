# wtex-bench: the accuracy-against-time sweep (docs/accuracy-vs-time.md). It
# drives wtex-simulate, wtex-encode, wtex-eval and wtex-view as subprocesses;
# it links only the container library (for the float16 emulation).
add_library(wtex_accuracy_time STATIC
  subprocess.cpp
  sweep_plan.cpp
  scene_variants.cpp
  float16_container.cpp
  measure.cpp
  report.cpp
  accuracy_time.cpp
)
target_link_libraries(wtex_accuracy_time PUBLIC wtex_container wtex_core nlohmann_json::nlohmann_json)

add_executable(wtex-bench wtex_bench_main.cpp)
target_link_libraries(wtex-bench PRIVATE wtex_accuracy_time wtex_cli)
target_compile_definitions(wtex-bench PRIVATE
  WTEX_SYSTEM_PYTHON="${WTEX_SYSTEM_PYTHON}"
  WTEX_ACCURACY_PLOT_SCRIPT="${CMAKE_CURRENT_SOURCE_DIR}/plot_accuracy_time.py")
