# The wtex-view window. The core test is Vulkan-free; the window test runs the
# real binary under Xvfb (xvfb-run) on lavapipe with validation on.
wtex_add_test(test_window_core
  SOURCES window_core_test.cpp ../headless/runtime_test_util.cpp
  LIBS wtex_window_core wtex_runtime)
add_dependencies(test_window_core wtex-simulate wtex-encode)

wtex_add_test(test_window_xvfb
  SOURCES window_xvfb_test.cpp xvfb_run.cpp ../headless/runtime_test_util.cpp
  LIBS wtex_runtime wtex_image)
add_dependencies(test_window_xvfb wtex-view wtex-simulate wtex-encode)
