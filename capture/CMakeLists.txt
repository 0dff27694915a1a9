# wtex-capture: V4L2 acquisition into capture sessions (docs/capture.md).
# wtex_capture holds everything but main(), so tests drive the same code
# through the frame-source seam (replay and fake-device sources).
pkg_check_modules(TURBOJPEG REQUIRED IMPORTED_TARGET libturbojpeg)

add_library(wtex_capture STATIC
  frame_format.cpp
  ycbcr.cpp
  mjpeg_planes.cpp
  frame_decoder.cpp
  response_curve.cpp
  frame_source.cpp
  interrupt.cpp
  v4l2_syscalls.cpp
  v4l2_query.cpp
  v4l2_source.cpp
  v4l2_controls.cpp
  v4l2_list.cpp
  replay_source.cpp
  recording_source.cpp
  calibration.cpp
  shot_plan.cpp
  operator_prompt.cpp
  capture_folder.cpp
  frame_averaging.cpp
  capture_run.cpp
)
target_link_libraries(wtex_capture PUBLIC wtex_session wtex_image wtex_mesh wtex_core nlohmann_json::nlohmann_json
                                   PRIVATE PkgConfig::TURBOJPEG)

add_executable(wtex-capture wtex_capture_main.cpp)
target_link_libraries(wtex-capture PRIVATE wtex_capture wtex_cli)
