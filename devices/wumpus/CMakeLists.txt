# The Wumpus world device: a pure world simulator (unit-tested) and the
# device manager executable around it.
add_library(wumpus_world STATIC wumpus_world.cpp)
target_include_directories(wumpus_world PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})

add_executable(indigolog-wumpus wumpus_main.cpp)
target_link_libraries(indigolog-wumpus PRIVATE wumpus_world indigolog_device_sdk)
set_target_properties(indigolog-wumpus PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
install(TARGETS indigolog-wumpus RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
