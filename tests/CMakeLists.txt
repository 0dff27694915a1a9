find_package(GTest REQUIRED)
include(GoogleTest)

# Under the sanitizers the test drivers themselves compile at -O0: the code
# they test (the libraries and programs) keeps the preset's -O2, and the
# drivers' own code is not where the time goes, while -O0 compiles them about
# three times faster (test sources were half of the asan build's compile
# time), which keeps CI (asan build + suite + fuzzers) inside its 30 minutes.
if(WTEX_SANITIZE)
  add_compile_options(-O0)
endif()

# wtex_add_test(NAME SOURCES a.cpp b.cpp LIBS lib1 lib2)
function(wtex_add_test name)
  cmake_parse_arguments(T "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE ${T_LIBS} GTest::gtest GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE
    WTEX_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    WTEX_BINARY_DIR="${PROJECT_BINARY_DIR}"
    WTEX_SYSTEM_PYTHON="${WTEX_SYSTEM_PYTHON}")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
endfunction()

wtex_add_test(test_core SOURCES common/core/atomic_file_test.cpp common/core/parallel_test.cpp common/core/progress_bar_test.cpp common/core/guarded_main_test.cpp LIBS wtex_core)

# Suites mirror the code: tests/<part>/<folder>, and tests/simulate for the
# top-level simulate/.
add_subdirectory(simulate)
file(GLOB wtex_test_dirs LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/*/*)
foreach(dir ${wtex_test_dirs})
  if(IS_DIRECTORY ${dir} AND EXISTS ${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
