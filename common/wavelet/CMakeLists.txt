# Daubechies wavelet core: filters, reference and fast n-D transforms,
# padding, sparse selection; plus the wtex-dwt tool.
add_library(wtex_wavelet STATIC
  filters.cpp
  transform_spec.cpp
  padding.cpp
  dwt_reference.cpp
  dwt_fast.cpp
  dwt.cpp
  sparse_selection.cpp
)
target_link_libraries(wtex_wavelet PUBLIC wtex_tensor wtex_core)

# The hot file gets -O3 and loop-vectorization help that keeps the binary
# portable (baseline x86-64 ISA). WTEX_WAVELET_NATIVE=ON opts into
# -march=native for a machine-specific build.
option(WTEX_WAVELET_NATIVE "Compile the fast DWT with -march=native" OFF)
set_source_files_properties(dwt_fast.cpp PROPERTIES COMPILE_OPTIONS "-O3;-fno-math-errno;-fno-trapping-math")
if(WTEX_WAVELET_NATIVE)
  set_property(SOURCE dwt_fast.cpp APPEND PROPERTY COMPILE_OPTIONS "-march=native")
endif()

add_executable(wtex-dwt
  tool/wtex_dwt_main.cpp
  tool/dwt_commands.cpp
)
target_link_libraries(wtex-dwt PRIVATE wtex_wavelet wtex_cli)
