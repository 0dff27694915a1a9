wtex_add_test(test_brdf
  SOURCES
    lambert_test.cpp
    oren_nayar_test.cpp
    torrance_sparrow_test.cpp
    ward_test.cpp
    robustness_test.cpp
  LIBS wtex_brdf)
