add_executable(wtex-eval wtex_eval_main.cpp)
target_link_libraries(wtex-eval PRIVATE wtex_encoder_core wtex_cli)
