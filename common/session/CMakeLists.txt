# Capture-session format (docs/session.md): types, loader, validator, writer.
find_package(glm REQUIRED)

add_library(wtex_session STATIC
  session.cpp
  session_json.cpp
  session_validate.cpp
  session_load.cpp
  session_writer.cpp
)
target_link_libraries(wtex_session
  PUBLIC wtex_core wtex_json wtex_image wtex_mesh wtex_tensor glm::glm nlohmann_json::nlohmann_json)
