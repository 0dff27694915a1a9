# Command-line conventions shared by every program (docs/cli.md): --version,
# -o/--output, --force, -q/--quiet, -v/--verbose, --threads, one-line parser
# errors, and the schema/version stamp of the JSON files they write.
set(WTEX_VERSION_CPP ${CMAKE_CURRENT_BINARY_DIR}/version_info.cpp)
add_custom_target(wtex_version_info
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DOUT=${WTEX_VERSION_CPP}
          -DVERSION=${PROJECT_VERSION} -P ${CMAKE_CURRENT_SOURCE_DIR}/version_info.cmake
  BYPRODUCTS ${WTEX_VERSION_CPP}
  COMMENT "git revision for --version"
  VERBATIM)
add_library(wtex_cli STATIC cli.cpp json_stamp.cpp interrupt_cleanup.cpp ${WTEX_VERSION_CPP})
add_dependencies(wtex_cli wtex_version_info)
target_link_libraries(wtex_cli PUBLIC wtex_core CLI11::CLI11 nlohmann_json::nlohmann_json)
