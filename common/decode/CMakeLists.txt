# CPU reference decoding of .wtex containers: the residual blocks (inverse
# n-D wavelet of the sparse coefficients) and the decoded reflection
# parameters. wtex-eval scores with it; the GPU runtime is tested against it.
add_library(wtex_decode STATIC
  albedo_codec.cpp
  block_decoder.cpp
  decoded_parameters.cpp
  view_interpolation.cpp
  point_decoder.cpp
)
target_link_libraries(wtex_decode PUBLIC wtex_container wtex_wavelet wtex_core)
