wtex_add_test(test_simulate
  SOURCES
    scene_parse_test.cpp
    geometry_test.cpp
    mesh_subdivision_test.cpp
    sensor_test.cpp
    session_roundtrip_test.cpp
    effect_counters_test.cpp
    analytic_pixel_test.cpp
    polarizer_test.cpp
    sensor_pipeline_test.cpp
    determinism_test.cpp
    bad_input_test.cpp
    bundled_scenes_test.cpp
    image_rigs_test.cpp
  LIBS wtex_simulate)
# The bad-input tests run the real tool to check exit codes and messages.
add_dependencies(test_simulate wtex-simulate)
