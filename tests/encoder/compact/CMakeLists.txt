wtex_add_test(test_compact_albedo
  SOURCES albedo_codec_test.cpp
  LIBS wtex_decode wtex_container)

wtex_add_test(test_compact_encode
  SOURCES compact_encode_test.cpp
  LIBS wtex_container nlohmann_json::nlohmann_json)
# The end-to-end test runs the real programs.
add_dependencies(test_compact_encode wtex-encode wtex-simulate wtex-eval)
target_include_directories(test_compact_encode PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../encode)
