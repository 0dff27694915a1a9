wtex_add_test(test_albedo_fit
  SOURCES albedo_fit_test.cpp
  LIBS nlohmann_json::nlohmann_json)
# The tests run the real programs.
add_dependencies(test_albedo_fit wtex-encode wtex-simulate wtex-eval)
