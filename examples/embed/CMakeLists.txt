# A program that embeds wavetex from an installed package, as an engine
# would: cmake -S examples/embed -B B -DCMAKE_PREFIX_PATH=PREFIX (the prefix
# cmake --install used). It is its own project: nothing here reaches into the
# wavetex source or build tree.
cmake_minimum_required(VERSION 3.20)
project(wavetex_embed LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

# WTEX_EMBED_VERSION: the version asked for (the install test asks for a
# wrong one to see it refused).
set(WTEX_EMBED_VERSION 0.1 CACHE STRING "wavetex version to require")
find_package(wavetex ${WTEX_EMBED_VERSION} CONFIG REQUIRED)

# The container reader and CPU decoder only: no Vulkan.
add_executable(embed_cpu embed_cpu.cpp ppm.cpp)
target_link_libraries(embed_cpu PRIVATE wavetex::container)

# The GPU decode + shading, read back, into an image of its own, and on a
# Vulkan device of its own recorded into its own command buffer (plain
# Vulkan: wavetex::runtime brings Vulkan::Vulkan with it).
add_executable(embed_gpu embed_gpu.cpp ppm.cpp target_image.cpp app_device.cpp app_render.cpp)
target_link_libraries(embed_gpu PRIVATE wavetex::runtime)
