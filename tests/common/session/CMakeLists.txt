wtex_add_test(test_session
  SOURCES session_roundtrip_test.cpp session_validation_test.cpp session_writer_test.cpp
          session_texel_test.cpp session_grid_test.cpp session_docs_test.cpp light_falloff_test.cpp
  LIBS wtex_session wtex_tensor nlohmann_json::nlohmann_json)
