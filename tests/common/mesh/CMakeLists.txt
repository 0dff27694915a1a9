wtex_add_test(test_mesh
  SOURCES gltf_duck_test.cpp gltf_bad_input_test.cpp mesh_ops_test.cpp
  LIBS wtex_mesh nlohmann_json::nlohmann_json)
