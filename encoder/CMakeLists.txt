# Offline tools: no Vulkan here. Each subfolder with a CMakeLists.txt is one
# part: simulate (wtex-simulate), core (the encoder pipeline), encode
# (wtex-encode). The simulator comes first: the pipeline uses its ray caster.
add_subdirectory(simulate)
foreach(part core baselines encode eval rd)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${part}/CMakeLists.txt)
    add_subdirectory(${part})
  endif()
endforeach()
