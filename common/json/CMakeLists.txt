# The strict JSON field reader of every project file parser (session.json,
# scene files): common/json/fields.h.
find_package(glm REQUIRED)

add_library(wtex_json STATIC fields.cpp)
target_link_libraries(wtex_json PUBLIC wtex_core glm::glm nlohmann_json::nlohmann_json)
