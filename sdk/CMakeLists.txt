# The public libraries (docs/embedding.md): shared, each with its own hidden
# copy of the internal static libraries it is built from, so an application
# sees only the API in sdk/include/wavetex and links nothing else of ours.
#   wavetex          (wavetex::container) container reader + CPU decode/render
#   wavetex_vulkan   (wavetex::runtime)   the Vulkan decode + shading
find_package(Vulkan REQUIRED)
set(wtex_sdk_include ${CMAKE_CURRENT_SOURCE_DIR}/include)

# What goes into a shared object must be position independent. The programs
# link the same archives: -fno-semantic-interposition keeps the inlining of
# functions within a file that -fPIC alone forbids (a function could be
# interposed), so the programs keep the inlining they had as -fPIE code.
set(wtex_sdk_internal wtex_core wtex_container wtex_tensor wtex_wavelet wtex_brdf wtex_decode wtex_image
                      wtex_runtime_cpu wtex_runtime)
set_target_properties(${wtex_sdk_internal} PROPERTIES POSITION_INDEPENDENT_CODE ON)
foreach(lib ${wtex_sdk_internal})
  target_compile_options(${lib} PRIVATE -fno-semantic-interposition)
endforeach()

# add_public_library(TARGET EXPORT_NAME SOURCES... LIBS ...)
function(wtex_add_public_library target export_name)
  cmake_parse_arguments(P "" "" "SOURCES;LIBS;PUBLIC_LIBS" ${ARGN})
  add_library(${target} SHARED ${P_SOURCES})
  add_library(wavetex::${export_name} ALIAS ${target})
  target_include_directories(${target} PUBLIC $<BUILD_INTERFACE:${wtex_sdk_include}>
                                              $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  target_link_libraries(${target} PRIVATE ${P_LIBS} PUBLIC ${P_PUBLIC_LIBS})
  target_compile_definitions(${target} PRIVATE WAVETEX_VERSION="${PROJECT_VERSION}")
  # Only the API is exported: the internal archives' symbols stay local,
  # so two of our libraries (or an application's own copy of a dependency)
  # never interpose on each other.
  target_link_options(${target} PRIVATE -Wl,--exclude-libs,ALL)
  # INSTALL_RPATH: libwavetex_vulkan finds libwavetex beside itself.
  set_target_properties(${target} PROPERTIES CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON
                                             EXPORT_NAME ${export_name} VERSION ${PROJECT_VERSION}
                                             SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR}
                                             INSTALL_RPATH "$ORIGIN")
endfunction()

wtex_add_public_library(wavetex container
  SOURCES object.cpp image_convert.cpp
  LIBS wtex_runtime_cpu wtex_container wtex_decode wtex_core)
wtex_add_public_library(wavetex_vulkan runtime
  SOURCES gpu_renderer.cpp frame_blit.cpp image_convert.cpp
  LIBS wtex_runtime
  PUBLIC_LIBS wavetex Vulkan::Vulkan)
