# Corpus replay of every fuzz target under the normal build (and so under
# the asan preset too): tests/fuzz/replay/replay_test.cpp calls each target's
# LLVMFuzzerTestOneInput on every file of its committed corpus
# (tests/fuzz/corpus/<name>: seeds, kept inputs, every crasher found) and of
# the bundled assets it is seeded from. docs/security.md.
find_package(glm REQUIRED)

set(fuzz_corpus ${PROJECT_SOURCE_DIR}/tests/fuzz/corpus)
set(fuzz_targets ${PROJECT_SOURCE_DIR}/tests/fuzz/targets)

function(wtex_add_fuzz_replay name)
  cmake_parse_arguments(R "" "" "SOURCES;LIBS;ASSETS" ${ARGN})
  set(corpora ${fuzz_corpus}/${name})
  foreach(a ${R_ASSETS})
    list(APPEND corpora ${PROJECT_SOURCE_DIR}/${a})
  endforeach()
  list(JOIN corpora "|" corpora_define)
  wtex_add_test(test_fuzz_replay_${name} SOURCES replay_test.cpp ${fuzz_targets}/fuzz_${name}.cpp ${R_SOURCES}
                LIBS ${R_LIBS})
  target_compile_definitions(test_fuzz_replay_${name} PRIVATE
    WTEX_FUZZ_TARGET="${name}" WTEX_FUZZ_CORPORA="${corpora_define}")
endfunction()

wtex_add_fuzz_replay(container LIBS wtex_container)
wtex_add_fuzz_replay(npy LIBS wtex_tensor ASSETS assets/demo)
wtex_add_fuzz_replay(png LIBS wtex_image)
wtex_add_fuzz_replay(exr LIBS wtex_image)
wtex_add_fuzz_replay(session LIBS wtex_session)
wtex_add_fuzz_replay(gltf LIBS wtex_mesh ASSETS assets/meshes)
wtex_add_fuzz_replay(scene
  SOURCES ${PROJECT_SOURCE_DIR}/simulate/scene_parse.cpp
          ${PROJECT_SOURCE_DIR}/simulate/rig_parse.cpp
  LIBS wtex_json
  ASSETS assets/scenes)
