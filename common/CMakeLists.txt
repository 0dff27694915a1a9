# The shared core linked by every program. The encoder never links Vulkan.
add_library(wtex_core STATIC
  core/result.cpp
  core/atomic_file.cpp
  core/parallel.cpp
  core/guarded_main.cpp
  core/progress_bar.cpp
)
target_link_libraries(wtex_core PUBLIC Threads::Threads)

foreach(part cli json tensor wavelet container decode baselines image mesh raycast brdf session)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${part}/CMakeLists.txt)
    add_subdirectory(${part})
  endif()
endforeach()
