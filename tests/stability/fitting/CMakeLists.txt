# Stability suite, fitting and the encoder's texel inputs (docs/stability.md).
wtex_add_test(test_stability_fitting
  SOURCES fitting_stability_test.cpp texel_stability_test.cpp
  LIBS wtex_encoder_core)
