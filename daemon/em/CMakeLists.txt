# The environment manager: the device port, device processes and their
# connections, the embedded internal device. Knows no Prolog, no cycle.
file(GLOB INDIGOLOG_EM_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(indigolog_em STATIC ${INDIGOLOG_EM_SOURCES})
target_include_directories(indigolog_em PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(indigolog_em PUBLIC indigolog_wire Boost::headers
                      nlohmann_json::nlohmann_json Threads::Threads)
