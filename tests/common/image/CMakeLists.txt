find_package(OpenEXR 3 REQUIRED)
wtex_add_test(test_image
  SOURCES srgb_test.cpp srgb_png_test.cpp exr_io_test.cpp png_io_test.cpp sample_test.cpp
  LIBS wtex_image OpenEXR::OpenEXR)
