# What goes over the daemon's sockets, pure (no Boost, no Prolog): the device
# framings and their decoder, term text, the exogenous port's line framer, and
# the accept policy both listening ports share. The daemon and every device
# (through devices/sdk) link it.
file(GLOB INDIGOLOG_WIRE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(indigolog_wire STATIC ${INDIGOLOG_WIRE_SOURCES})
target_include_directories(indigolog_wire PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(indigolog_wire PUBLIC nlohmann_json::nlohmann_json)
