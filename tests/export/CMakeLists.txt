# The tiny_container fixture, shared by tests/export/gltf and tests/install/embed.
set(WTEX_TINY_DIR ${PROJECT_BINARY_DIR}/tests/tiny_container CACHE INTERNAL "")
add_test(NAME tiny_container
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/make_tiny_container.sh ${PROJECT_BINARY_DIR}/bin ${WTEX_TINY_DIR})
set_tests_properties(tiny_container PROPERTIES FIXTURES_SETUP tiny_container TIMEOUT 300)
