# The device SDK: what a device manager needs to talk to indigologd's EM.
add_library(indigolog_device_sdk STATIC device_options.cpp device_client.cpp)
target_include_directories(indigolog_device_sdk PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(indigolog_device_sdk PUBLIC indigolog_wire Threads::Threads)
