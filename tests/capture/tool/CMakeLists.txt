find_package(OpenEXR REQUIRED)
wtex_add_test(test_capture_tool
  SOURCES replay_session_test.cpp capture_errors_test.cpp interruption_test.cpp camera_test.cpp
  LIBS wtex_capture wtex_session wtex_mesh wtex_image nlohmann_json::nlohmann_json)
# The tests run the real programs.
add_dependencies(test_capture_tool wtex-capture wtex-encode)
