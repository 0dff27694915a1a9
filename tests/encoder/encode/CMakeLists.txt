find_package(OpenEXR REQUIRED)
wtex_add_test(test_encode
  SOURCES encode_end_to_end_test.cpp encode_bad_input_test.cpp eval_test.cpp texel_density_encode_test.cpp
  LIBS wtex_encoder_core wtex_container wtex_session wtex_image nlohmann_json::nlohmann_json OpenEXR::OpenEXR)
# The tests run the real programs.
add_dependencies(test_encode wtex-encode wtex-simulate wtex-eval)
