add_executable(wtex-encode wtex_encode_main.cpp)
target_link_libraries(wtex-encode PRIVATE wtex_encoder wtex_cli)
