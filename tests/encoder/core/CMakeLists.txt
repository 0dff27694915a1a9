wtex_add_test(test_encoder_core
  SOURCES atlas_test.cpp texel_density_test.cpp separation_test.cpp lambert_fit_test.cpp specular_fit_test.cpp shadow_masks_test.cpp
          model_terms_test.cpp depth_map_test.cpp
  LIBS wtex_encoder_core wtex_raycast nlohmann_json::nlohmann_json)
add_dependencies(test_encoder_core wtex-simulate)
