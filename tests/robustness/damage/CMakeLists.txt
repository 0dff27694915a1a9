# Damaged sessions through the real wtex-encode, and the readers' caps.
find_package(OpenEXR REQUIRED)
wtex_add_test(test_robustness_damage
  SOURCES session_damage_test.cpp reader_caps_test.cpp
  LIBS wtex_session wtex_mesh wtex_image wtex_core nlohmann_json::nlohmann_json OpenEXR::OpenEXR)
add_dependencies(test_robustness_damage wtex-encode wtex-simulate)
