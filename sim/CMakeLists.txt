# Simulation layer (scenes, controller, contact, logging, rendering) and the thin tools.
# Each module folder has its own CMakeLists.txt; tools land in build/bin.
add_subdirectory(tools)
foreach(module render collide studies safety report workspace motion examples python)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${module}/CMakeLists.txt)
    add_subdirectory(${module})
  endif()
endforeach()
