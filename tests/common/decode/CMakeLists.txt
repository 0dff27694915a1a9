wtex_add_test(test_decode
  SOURCES block_decoder_decomposition_test.cpp mixed_side_decode_test.cpp point_decoder_test.cpp patch_lookup_test.cpp
  LIBS wtex_decode wtex_container wtex_wavelet)
