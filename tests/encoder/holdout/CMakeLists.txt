wtex_add_test(test_holdout
  SOURCES holdout_unit_test.cpp holdout_end_to_end_test.cpp
  LIBS wtex_encoder_core wtex_session nlohmann_json::nlohmann_json)
# The end-to-end test runs the real programs.
add_dependencies(test_holdout wtex-encode wtex-simulate wtex-eval)
