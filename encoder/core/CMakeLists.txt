find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(glm REQUIRED)
# The encoder's building blocks (docs/encoder.md, "Pipeline"): atlas,
# sampling, separation, fitting, residual, coefficient passes, container
# assembly, and the Method interface the methods implement.
add_library(wtex_encoder_core STATIC
  atlas.cpp
  texel_density.cpp
  texel_geometry.cpp
  separation.cpp
  lambert_fit.cpp
  specular_fit.cpp
  reflection_model.cpp
  capture_grid.cpp
  texel_sampler.cpp
  depth_map.cpp
  shadow_masks.cpp
  sample_cache.cpp
  disk_sample_store.cpp
  session_sampling.cpp
  texel_stream.cpp
  texel_session.cpp
  texel_coefficients.cpp
  residual_fill.cpp
  residual_blocks.cpp
  model_terms.cpp
  block_transform.cpp
  coefficient_passes.cpp
  pass_gathering.cpp
  cluster.cpp
  container_assembly.cpp
  encode_options.cpp
  encode_report.cpp
  model_fit.cpp
  method.cpp
  evaluation.cpp
  decoded_model.cpp
  point_evaluation.cpp
  albedo_score.cpp
  model_split_score.cpp
  image_space_score.cpp
  holdout.cpp
)
target_link_libraries(wtex_encoder_core
  PUBLIC wtex_core wtex_mesh wtex_session wtex_brdf wtex_wavelet wtex_container wtex_decode wtex_baselines Eigen3::Eigen glm::glm
  PRIVATE wtex_raycast)
