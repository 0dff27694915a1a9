# The wtex-view window (docs/runtime.md, "The window"): GLFW + Vulkan
# swapchain + Dear ImGui (Debian libimgui-dev 1.86).
find_package(glfw3 REQUIRED)
find_library(WTEX_IMGUI_LIBRARY imgui REQUIRED)
find_path(WTEX_IMGUI_INCLUDE_DIR imgui.h PATH_SUFFIXES imgui REQUIRED)
# Debian builds libimgui.a without its bundled stb_truetype / stb_rect_pack:
# they come from libstb (a dependency of libimgui-dev).
find_library(WTEX_STB_LIBRARY stb REQUIRED)
# Debian ships the GLFW and Vulkan backend sources as examples only; they are
# compiled from there (never copied into this repository). The objects of
# the same name inside libimgui.a are then not pulled in by the linker.
set(WTEX_IMGUI_BACKEND_DIR /usr/share/doc/libimgui-dev/examples/backends CACHE PATH
    "Folder holding imgui_impl_glfw.cpp and imgui_impl_vulkan.cpp")
foreach(f imgui_impl_glfw.cpp imgui_impl_vulkan.cpp)
  if(NOT EXISTS ${WTEX_IMGUI_BACKEND_DIR}/${f})
    message(FATAL_ERROR "${WTEX_IMGUI_BACKEND_DIR}/${f} is missing (apt-get install libimgui-dev)")
  endif()
endforeach()
add_library(wtex_imgui_backends STATIC
  ${WTEX_IMGUI_BACKEND_DIR}/imgui_impl_glfw.cpp
  ${WTEX_IMGUI_BACKEND_DIR}/imgui_impl_vulkan.cpp)
target_include_directories(wtex_imgui_backends SYSTEM PUBLIC ${WTEX_IMGUI_INCLUDE_DIR} ${WTEX_IMGUI_INCLUDE_DIR}/backends)
target_compile_options(wtex_imgui_backends PRIVATE -w)  # third-party code, built as shipped
target_link_libraries(wtex_imgui_backends PUBLIC ${WTEX_IMGUI_LIBRARY} ${WTEX_STB_LIBRARY} glfw Vulkan::Vulkan)

# Vulkan-free pieces (script, camera, error figures, container facts): unit-tested alone.
add_library(wtex_window_core STATIC
  render_choice.cpp
  viewer_script.cpp
  orbit_camera.cpp
  axis_controls.cpp
  image_compare.cpp
  container_facts.cpp
  plot_axis.cpp)
target_link_libraries(wtex_window_core PUBLIC wtex_runtime_cpu)

add_library(wtex_window STATIC
  glfw_window.cpp
  window_presenter.cpp
  reference_cache.cpp
  overlay_panel.cpp
  texel_window.cpp
  session_ratio.cpp
  captured_photo.cpp
  window_app.cpp)
# wtex_encoder_core: the session sampler, for the ratio's raw bytes (session_ratio.h).
target_link_libraries(wtex_window PUBLIC wtex_window_core wtex_runtime wtex_imgui_backends wtex_cli wtex_encoder_core)

target_link_libraries(wtex-view PRIVATE wtex_window)
