# Texel sessions through the encoder: every method on a reduced 4-D grid of
# assets/scenes/oren-nayar-4d.json, the direct coefficient path against the
# streamed one, masked samples, wtex-eval --at, and bad input.
wtex_add_test(test_texel_encode
  SOURCES texel_encode_test.cpp
  LIBS wtex_encoder nlohmann_json::nlohmann_json)
add_dependencies(test_texel_encode wtex-encode wtex-simulate wtex-eval)
