add_executable(indigolog-simulator simulator_main.cpp simulator_script.cpp)
target_link_libraries(indigolog-simulator PRIVATE indigolog_device_sdk)
set_target_properties(indigolog-simulator PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
install(TARGETS indigolog-simulator RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
