# One class per encoding method (docs/encoder.md, "Methods") and
# make_method(), the one place that knows them all.
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
add_library(wtex_encoder_methods STATIC
  residual_selection.cpp
  wavelet_texture_method.cpp
  model_only_method.cpp
  image_based_method.cpp
  baseline_common.cpp
  eigen_texture_coder.cpp
  eigen_texture_method.cpp
  jpeg2000_method.cpp
  make_method.cpp
)
target_link_libraries(wtex_encoder_methods PUBLIC wtex_encoder_budget wtex_encoder_core wtex_baselines
                                           PRIVATE Eigen3::Eigen)
