# The command-line conventions of every program (docs/cli.md): --version, a
# bad option and a bad output path, run against the real executables.
wtex_add_test(test_cli_conventions SOURCES cli_conventions_test.cpp json_stamp_test.cpp json_outputs_test.cpp
  LIBS wtex_cli nlohmann_json::nlohmann_json)
target_compile_definitions(test_cli_conventions PRIVATE WTEX_PROJECT_VERSION="${PROJECT_VERSION}")
foreach(tool wtex-simulate wtex-encode wtex-eval wtex-rd wtex-dwt wtex-inspect wtex-view wtex-capture wtex-bench wtex-export)
  if(TARGET ${tool})
    add_dependencies(test_cli_conventions ${tool})
  endif()
endforeach()
