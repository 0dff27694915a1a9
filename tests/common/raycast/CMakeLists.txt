wtex_add_test(test_raycast SOURCES raycaster_test.cpp LIBS wtex_raycast)
