# What cmake --install puts under the prefix (docs/embedding.md):
#   bin/                       the programs
#   lib/                       libwavetex.so (wavetex::container), libwavetex_vulkan.so (wavetex::runtime)
#   include/wavetex/           the public headers
#   lib/cmake/wavetex/         the CMake package (find_package(wavetex CONFIG))
#   share/doc/wavetex/         README, the reference docs, third-party notes
# The shaders are compiled into the programs and libwavetex_vulkan.so.
include(CMakePackageConfigHelpers)

# wtex-rd and wtex-bench run plotting scripts from the source tree, so they
# stay build-tree tools and are not installed.
set(wtex_installed_programs wtex-simulate wtex-encode wtex-eval wtex-inspect wtex-dwt wtex-view wtex-capture
                            wtex-export)
foreach(program ${wtex_installed_programs})
  if(TARGET ${program})
    install(TARGETS ${program} RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT programs)
  endif()
endforeach()

set(wtex_package_dir ${CMAKE_INSTALL_LIBDIR}/cmake/wavetex)
install(TARGETS wavetex wavetex_vulkan EXPORT wavetexTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT libraries
  INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/sdk/include/wavetex DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}
        COMPONENT libraries)
install(EXPORT wavetexTargets NAMESPACE wavetex:: DESTINATION ${wtex_package_dir} COMPONENT libraries)

configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/wavetexConfig.cmake.in
  ${PROJECT_BINARY_DIR}/package/wavetexConfig.cmake INSTALL_DESTINATION ${wtex_package_dir})
# 0.x: a minor version may change the API, so only the same minor agrees.
write_basic_package_version_file(${PROJECT_BINARY_DIR}/package/wavetexConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/package/wavetexConfig.cmake ${PROJECT_BINARY_DIR}/package/wavetexConfigVersion.cmake
        DESTINATION ${wtex_package_dir} COMPONENT libraries)

install(FILES ${PROJECT_SOURCE_DIR}/README.md ${PROJECT_SOURCE_DIR}/third_party_notes.md
        DESTINATION ${CMAKE_INSTALL_DOCDIR} COMPONENT docs)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/docs/ DESTINATION ${CMAKE_INSTALL_DOCDIR}/docs COMPONENT docs
        FILES_MATCHING PATTERN "*.md" PATTERN "*.png")

# cpack -G DEB (from the build folder): one package with all of the above.
set(CPACK_PACKAGE_NAME wavetex)
set(CPACK_PACKAGE_CONTACT "wavetex maintainers <wavetex@localhost>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "Wavelet-Texture appearance codec: capture, encode, view")
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
include(CPack)
