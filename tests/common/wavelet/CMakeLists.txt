wtex_add_test(test_wavelet
  SOURCES
    filters_test.cpp
    transform_test.cpp
    decomposition_test.cpp
    fast_vs_reference_test.cpp
    padding_test.cpp
    sparse_selection_test.cpp
    pywt_agreement_test.cpp
    dwt_tool_test.cpp
  LIBS wtex_wavelet)
# The agreement and tool tests run the real program.
add_dependencies(test_wavelet wtex-dwt)
