# Every encoding method end to end on small scenes, compared byte for byte
# with the containers the encoder wrote before its methods became objects
# (golden_containers.json): a refactor of the pipeline must not change a bit.
wtex_add_test(test_encoder_methods
  SOURCES container_identity_test.cpp
  LIBS nlohmann_json::nlohmann_json PkgConfig::XXHASH)
# It links no project library, so the tree's include path comes here.
target_include_directories(test_encoder_methods PRIVATE ${PROJECT_SOURCE_DIR})
add_dependencies(test_encoder_methods wtex-encode wtex-simulate)

# validate() and make_method().
wtex_add_test(test_encoder_validate SOURCES validate_test.cpp LIBS wtex_encoder_methods)
