# wtex-bench accuracy-time: unit tests of its report arithmetic and float16
# rounding, and a --quick smoke run of the whole tool on a tiny simulated
# session (it drives the real programs, wtex-view on lavapipe with validation).
if(WTEX_BUILD_BENCH)
  wtex_add_test(test_accuracy_time
    SOURCES report_test.cpp float16_test.cpp quick_sweep_test.cpp
    LIBS wtex_accuracy_time nlohmann_json::nlohmann_json)
  add_dependencies(test_accuracy_time wtex-bench wtex-simulate wtex-encode wtex-eval wtex-view)
endif()
