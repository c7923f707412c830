# The wire framing: pure, no Boost, no Prolog. The daemon and every device link it.
set(INDIGOLOG_FRAMING_SOURCES
    ${CMAKE_CURRENT_SOURCE_DIR}/term_text.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/framing.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/frame_decoder.cpp)
add_library(indigolog_framing STATIC ${INDIGOLOG_FRAMING_SOURCES})
target_include_directories(indigolog_framing PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(indigolog_framing PUBLIC nlohmann_json::nlohmann_json)

# The environment manager: sockets, devices, processes. Knows no Prolog, no cycle.
file(GLOB INDIGOLOG_EM_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(REMOVE_ITEM INDIGOLOG_EM_SOURCES ${INDIGOLOG_FRAMING_SOURCES})
add_library(indigolog_em STATIC ${INDIGOLOG_EM_SOURCES})
target_include_directories(indigolog_em PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(indigolog_em PUBLIC indigolog_framing Boost::headers
                      nlohmann_json::nlohmann_json Threads::Threads)
