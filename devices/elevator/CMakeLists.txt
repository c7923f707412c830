add_executable(indigolog-elevator elevator_main.cpp building.cpp)
target_link_libraries(indigolog-elevator PRIVATE indigolog_device_sdk)
set_target_properties(indigolog-elevator PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
install(TARGETS indigolog-elevator RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
