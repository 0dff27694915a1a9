# wtex-export: unit tests on the sample container, and the CLI on the
# tiny_container fixture, checked by the Khronos glTF-Validator (node +
# tools/gltf-validator, installed by scripts/install-deps) and read back by
# tinygltf. Not wtex_add_test: the discovered tests need the fixture.
find_package(TinyGLTF REQUIRED)
find_program(WTEX_NODE node REQUIRED)
set(wtex_validator ${PROJECT_SOURCE_DIR}/tools/gltf-validator/validate.js)

add_executable(test_export export_unit_test.cpp export_cli_test.cpp
                           ${PROJECT_SOURCE_DIR}/tests/common/container/sample_container.cpp)
target_link_libraries(test_export PRIVATE wtex_export wtex_mesh wtex_image TinyGLTF::TinyGLTF
                                          GTest::gtest GTest::gtest_main)
target_compile_definitions(test_export PRIVATE
  WTEX_BINARY_DIR="${PROJECT_BINARY_DIR}"
  WTEX_TINY_CONTAINER="${WTEX_TINY_DIR}/tiny.wtex"
  WTEX_NODE="${WTEX_NODE}"
  WTEX_GLTF_VALIDATOR="${wtex_validator}")
add_dependencies(test_export wtex-export wtex-simulate wtex-encode)
gtest_discover_tests(test_export DISCOVERY_TIMEOUT 60
                     PROPERTIES TIMEOUT 300 FIXTURES_REQUIRED tiny_container)
# The validator must be installed, not skipped: scripts/install-deps does it.
if(NOT EXISTS ${PROJECT_SOURCE_DIR}/tools/gltf-validator/node_modules/gltf-validator)
  message(WARNING "tools/gltf-validator is not installed (scripts/install-deps): the ExportCli tests will fail")
endif()
