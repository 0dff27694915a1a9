# wtex-encode as the processes of an mpirun launch (docs/scale.md): the
# container byte-identical to one process, a failure in one process's share
# reported once, a killed process leaving nothing behind.
wtex_add_test(test_encoder_mpi SOURCES mpi_encode_test.cpp LIBS nlohmann_json::nlohmann_json)
target_include_directories(test_encoder_mpi PRIVATE ${PROJECT_SOURCE_DIR})
add_dependencies(test_encoder_mpi wtex-encode wtex-simulate)
if(WTEX_ENCODE_HAS_MPI)
  target_compile_definitions(test_encoder_mpi PRIVATE WTEX_ENCODE_HAS_MPI=1)
endif()
