# Image I/O: linear float EXR (OpenEXR) and 8/16-bit PNG (libpng).
find_package(OpenEXR 3 REQUIRED)
find_package(PNG REQUIRED)

add_library(wtex_image STATIC
  image.cpp
  srgb.cpp
  exr_io.cpp
  exr_header_check.cpp
  png_io.cpp
  image_io.cpp
  sample.cpp
)
target_link_libraries(wtex_image PUBLIC wtex_core PRIVATE OpenEXR::OpenEXR PNG::PNG)
