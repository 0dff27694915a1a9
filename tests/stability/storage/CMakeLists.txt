# Stability suite, quantization, storage and view interpolation (docs/stability.md).
wtex_add_test(test_stability_storage
  SOURCES quantization_stability_test.cpp interpolation_stability_test.cpp
  LIBS wtex_encoder_core)
