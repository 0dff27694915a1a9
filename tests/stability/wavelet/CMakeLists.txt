# Stability suite, wavelets (docs/stability.md).
wtex_add_test(test_stability_wavelet SOURCES wavelet_stability_test.cpp LIBS wtex_wavelet)
