# CPU reference decoding of .wtex containers: the residual blocks (inverse
# n-D wavelet of the sparse coefficients) and the decoded reflection
# parameters, the patch lookup and the point-light shading that read them.
# wtex-eval scores with it; the GPU runtime is tested against it.
find_package(glm REQUIRED)

add_library(wtex_decode STATIC
  albedo_codec.cpp
  block_decoder.cpp
  decoded_parameters.cpp
  point_light_shading.cpp
  view_interpolation.cpp
  point_decoder.cpp
  axis_positions.cpp
)
target_link_libraries(wtex_decode PUBLIC wtex_container wtex_wavelet wtex_brdf wtex_core glm::glm)
