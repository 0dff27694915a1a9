# The two baseline methods (eigen-texture, jpeg2000): their codecs and
# sections directly, and wtex-encode / wtex-eval / wtex-rd end to end on a
# small simulated session.
pkg_check_modules(OPENJP2_TEST REQUIRED IMPORTED_TARGET libopenjp2)
wtex_add_test(test_baseline_codecs
  SOURCES jpeg2000_codec_test.cpp eigen_texture_codec_test.cpp
  LIBS wtex_baselines wtex_container PkgConfig::OPENJP2_TEST)

wtex_add_test(test_baseline_encode
  SOURCES baseline_encode_test.cpp
  LIBS wtex_baselines wtex_container nlohmann_json::nlohmann_json)
# The end-to-end tests run the real programs.
add_dependencies(test_baseline_encode wtex-encode wtex-simulate wtex-eval wtex-rd)
target_include_directories(test_baseline_encode PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../encode)
