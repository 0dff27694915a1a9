cmake_minimum_required(VERSION 3.25)
project(wavetex VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(WTEX_BUILD_TESTS "Build the GoogleTest suite" ON)
option(WTEX_BUILD_BENCH "Build the benchmarks in bench/" ON)
option(WTEX_SANITIZE "Build with AddressSanitizer + UndefinedBehaviorSanitizer" OFF)
option(ENABLE_FUZZING "Build libFuzzer targets (needs clang)" OFF)

add_compile_options(-Wall -Wextra -Wpedantic)
if(WTEX_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()
if(ENABLE_FUZZING)
  # Everything gets ASan + UBSan; only the parsers the fuzz targets exercise
  # get libFuzzer's coverage hooks (tests/fuzz/CMakeLists.txt). Hooks on every
  # comparison of the encoder's and the runtime's inner loops cost the asan
  # suite about a third of its time for no fuzzing benefit (docs/security.md).
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

# Every program lands in <build>/bin, where tests and scripts look for it.
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)

include(GNUInstallDirs)

find_package(Threads REQUIRED)
find_package(PkgConfig REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
pkg_check_modules(XXHASH REQUIRED IMPORTED_TARGET libxxhash)

# Debian's python3 carries python3-numpy and python3-pywt; a pyenv or venv
# python earlier on PATH usually does not, so tests and benches use this one.
find_program(WTEX_SYSTEM_PYTHON NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH REQUIRED)

add_subdirectory(common)
foreach(part simulate encoder capture runtime sdk export)
  if(EXISTS ${PROJECT_SOURCE_DIR}/${part}/CMakeLists.txt)
    add_subdirectory(${part})
  endif()
endforeach()

if(WTEX_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(WTEX_BUILD_BENCH)
  add_subdirectory(bench)
endif()
if(ENABLE_FUZZING)
  add_subdirectory(tests/fuzz)
endif()

# cmake --install: programs, docs, the public libraries and their CMake
# package (docs/embedding.md); cpack -G DEB packs the same tree.
include(cmake/install.cmake)
