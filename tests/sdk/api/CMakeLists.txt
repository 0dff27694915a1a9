# The public CPU API, linked from the build tree as an application would link
# the installed wavetex::container (tests/install/embed does that part).
add_executable(test_public_api public_api_test.cpp)
target_link_libraries(test_public_api PRIVATE wavetex::container GTest::gtest GTest::gtest_main)
target_compile_definitions(test_public_api PRIVATE WTEX_TINY_CONTAINER="${WTEX_TINY_DIR}/tiny.wtex"
                                                   WTEX_PROJECT_VERSION="${PROJECT_VERSION}")
add_dependencies(test_public_api wtex-simulate wtex-encode)
gtest_discover_tests(test_public_api DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300 FIXTURES_REQUIRED tiny_container)
