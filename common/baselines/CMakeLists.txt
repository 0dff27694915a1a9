# CPU decoders (and the OpenJPEG wrapper) of the two baseline methods that
# wtex-encode can write and wtex-eval scores: eigen-texture (per-triangle
# PCA) and jpeg2000 (OpenJPEG per view). docs/encoder.md, "Methods".
pkg_check_modules(OPENJP2 REQUIRED IMPORTED_TARGET libopenjp2)
add_library(wtex_baselines STATIC
  jpeg2000_codec.cpp
  eigen_texture_codec.cpp
  baseline_decoder.cpp
)
target_link_libraries(wtex_baselines
  PUBLIC wtex_container wtex_decode wtex_core
  PRIVATE PkgConfig::OPENJP2)
