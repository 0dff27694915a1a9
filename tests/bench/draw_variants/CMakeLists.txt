# bench_draw_variants runs (not timed): every variant compiles and draws, and
# an edit that no longer matches the shader stops it with a message.
if(WTEX_BUILD_BENCH)
  wtex_add_test(test_draw_variants
    SOURCES draw_variants_test.cpp ../../runtime/headless/runtime_test_util.cpp
    LIBS wtex_runtime)
  add_dependencies(test_draw_variants bench_draw_variants wtex-simulate wtex-encode)
endif()
