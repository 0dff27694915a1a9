wtex_add_test(test_albedo_fit
  SOURCES albedo_fit_test.cpp
  LIBS nlohmann_json::nlohmann_json)
# The tests run the real programs.
# It links no project library, so the tree's include path comes here.
target_include_directories(test_albedo_fit PRIVATE ${PROJECT_SOURCE_DIR})
add_dependencies(test_albedo_fit wtex-encode wtex-simulate wtex-eval)
