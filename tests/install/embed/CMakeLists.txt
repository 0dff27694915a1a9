# cmake --install into a temporary prefix, then examples/embed built against
# it and run (embed_test.sh). Needs what the install copies: the programs and
# the public libraries.
set(wtex_embed_link_flags "")
if(WTEX_SANITIZE OR ENABLE_FUZZING)
  set(wtex_embed_link_flags "-fsanitize=address,undefined")
endif()
add_test(NAME install_embed
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/embed_test.sh ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR}
          ${WTEX_TINY_DIR}/tiny.wtex ${CMAKE_CXX_COMPILER} "${wtex_embed_link_flags}")
set_tests_properties(install_embed PROPERTIES FIXTURES_REQUIRED tiny_container TIMEOUT 300)
