# Stability suite, float16 decode (docs/stability.md): a coefficient beyond
# the half range through wtex-view's --precision fp16 path on lavapipe
# (validation on). Uses the runtime tests' sphere container helper.
wtex_add_test(test_stability_float16
  SOURCES float16_overflow_stability_test.cpp ${PROJECT_SOURCE_DIR}/tests/runtime/headless/runtime_test_util.cpp
  LIBS wtex_runtime)
target_include_directories(test_stability_float16 PRIVATE ${PROJECT_SOURCE_DIR}/tests/runtime/headless)
add_dependencies(test_stability_float16 wtex-view wtex-simulate wtex-encode)
