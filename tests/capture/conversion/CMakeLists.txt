pkg_check_modules(TURBOJPEG_TEST REQUIRED IMPORTED_TARGET libturbojpeg)
wtex_add_test(test_capture_conversion
  SOURCES ycbcr_test.cpp frame_decoder_test.cpp response_curve_test.cpp replay_test.cpp calibration_test.cpp
  LIBS wtex_capture PkgConfig::TURBOJPEG_TEST)
