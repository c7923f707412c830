# Each device manager (and the SDK they share) is a folder with its own CMakeLists.
# Devices are separate executables; they share with the daemon only the framing.
foreach(dir sdk simulator elevator wumpus)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
