# libFuzzer targets (docs/security.md). Added by the top-level CMakeLists.txt
# only with -DENABLE_FUZZING=ON, which needs clang, builds everything with
# ASan + UBSan and the parsers below with coverage; scripts/fuzz configures build/fuzz
# that way and runs each target for a bounded time. The same target sources
# are replayed over the saved corpus under the normal build by
# tests/fuzz/replay.
find_package(glm REQUIRED)
find_package(OpenEXR 3 REQUIRED)
find_package(GTest REQUIRED)

# libFuzzer's coverage hooks go on the code the targets parse with: these
# libraries and each target's own sources. The rest of the build (encoder,
# runtime, tests) carries ASan + UBSan only, so the asan suite that shares
# this build is not slowed by hooks nobody reads.
foreach(lib wtex_core wtex_json wtex_container wtex_tensor wtex_image wtex_session wtex_mesh)
  target_compile_options(${lib} PRIVATE -fsanitize=fuzzer-no-link)
endforeach()

function(wtex_add_fuzzer name)
  cmake_parse_arguments(F "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${F_SOURCES})
  target_link_libraries(${name} PRIVATE ${F_LIBS})
  target_compile_options(${name} PRIVATE -fsanitize=fuzzer-no-link)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
endfunction()

wtex_add_fuzzer(fuzz_container SOURCES targets/fuzz_container.cpp LIBS wtex_container)
wtex_add_fuzzer(fuzz_npy SOURCES targets/fuzz_npy.cpp LIBS wtex_tensor)
wtex_add_fuzzer(fuzz_png SOURCES targets/fuzz_png.cpp LIBS wtex_image)
wtex_add_fuzzer(fuzz_exr SOURCES targets/fuzz_exr.cpp LIBS wtex_image)
wtex_add_fuzzer(fuzz_session SOURCES targets/fuzz_session.cpp LIBS wtex_session)
wtex_add_fuzzer(fuzz_gltf SOURCES targets/fuzz_gltf.cpp LIBS wtex_mesh)
# The scene parser alone, without the ray caster it ships with.
wtex_add_fuzzer(fuzz_scene
  SOURCES targets/fuzz_scene.cpp
          ${PROJECT_SOURCE_DIR}/simulate/scene_parse.cpp
          ${PROJECT_SOURCE_DIR}/simulate/rig_parse.cpp
  LIBS wtex_json)

# Regenerates the seed-* files of tests/fuzz/corpus (not run by CI).
add_executable(fuzz_make_seeds tools/make_seeds.cpp ${PROJECT_SOURCE_DIR}/tests/common/container/sample_container.cpp)
target_link_libraries(fuzz_make_seeds PRIVATE wtex_container wtex_session wtex_mesh wtex_image wtex_tensor
                                              OpenEXR::OpenEXR GTest::gtest)
