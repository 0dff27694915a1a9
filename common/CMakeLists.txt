# The shared core linked by every program. The encoder never links Vulkan.
add_library(wtex_core STATIC
  core/result.cpp
  core/atomic_file.cpp
  core/parallel.cpp
  core/guarded_main.cpp
  core/progress_bar.cpp
  core/base64.cpp
  core/allocator_tuning.cpp
)
target_link_libraries(wtex_core PUBLIC Threads::Threads)
# Project-rooted includes (#include "common/core/result.h") for everything
# that links the core, in the build tree only: internal headers are never
# installed (the public ones are in sdk/include, docs/embedding.md).
target_include_directories(wtex_core PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>)

foreach(part cli json tensor wavelet container decode baselines image mesh raycast brdf session)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${part}/CMakeLists.txt)
    add_subdirectory(${part})
  endif()
endforeach()
