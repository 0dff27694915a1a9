# wtex_container: the .wtex format (docs/container.md), its validating reader
# and its atomic writer; wtex-inspect prints what a container holds.
# zstd codes the compact coefficient and albedo encodings.
pkg_check_modules(ZSTD REQUIRED IMPORTED_TARGET libzstd)
# Imath: the float <-> binary16 conversions of float16.cpp (OpenEXR's own).
find_package(Imath 3 REQUIRED)
add_library(wtex_container STATIC
  format.cpp
  byte_io.cpp
  checksum.cpp
  metadata_section.cpp
  mesh_section.cpp
  atlas_section.cpp
  diffuse_section.cpp
  specular_section.cpp
  coefficients_section.cpp
  float16.cpp
  compact_coefficients.cpp
  binary_range_coder.cpp
  coefficient_tree_codec.cpp
  entry_order.cpp
  eigen_texture_section.cpp
  jpeg2000_section.cpp
  zstd_frame.cpp
  container_layout.cpp
  container_reader.cpp
  container_writer.cpp
  container_report.cpp
)
target_link_libraries(wtex_container
  PUBLIC wtex_core nlohmann_json::nlohmann_json
  PRIVATE PkgConfig::XXHASH PkgConfig::ZSTD Imath::Imath)

add_executable(wtex-inspect inspect/wtex_inspect_main.cpp)
target_link_libraries(wtex-inspect PRIVATE wtex_container wtex_cli)
