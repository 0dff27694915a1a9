# n-D tensor type and the .npy reader/writer.
add_library(wtex_tensor STATIC
  tensor.cpp
  npy.cpp
)
target_link_libraries(wtex_tensor PUBLIC wtex_core)
