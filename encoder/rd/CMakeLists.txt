add_executable(wtex-rd wtex_rd_main.cpp rd_sweep.cpp rd_table.cpp)
target_link_libraries(wtex-rd PRIVATE wtex_encoder wtex_cli nlohmann_json::nlohmann_json)
target_compile_definitions(wtex-rd PRIVATE WTEX_PLOT_SCRIPT="${PROJECT_SOURCE_DIR}/scripts/plot_rd.py"
                                           WTEX_SYSTEM_PYTHON="${WTEX_SYSTEM_PYTHON}")
