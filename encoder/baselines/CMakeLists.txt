# The two baseline methods of wtex-encode (docs/encoder.md, "Methods"):
# eigen-texture (per-triangle PCA) and jpeg2000 (OpenJPEG per view). They are
# part of the encoder pipeline library, which dispatches to them.
target_sources(wtex_encoder_core PRIVATE
  baseline_common.cpp
  baseline_encoder.cpp
  eigen_texture_encoder.cpp
  jpeg2000_encoder.cpp
)
target_link_libraries(wtex_encoder_core PUBLIC wtex_baselines)
