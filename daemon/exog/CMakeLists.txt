# The exogenous port: the TCP server users reach with `nc`, its sessions,
# per-connection rate limit and the reply texts. Knows no Prolog, no cycle:
# each complete line goes to an ExogLineHandler (the cycle's).
file(GLOB INDIGOLOG_EXOG_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(indigolog_exog STATIC ${INDIGOLOG_EXOG_SOURCES})
target_include_directories(indigolog_exog PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(indigolog_exog PUBLIC indigolog_wire Boost::headers
                      nlohmann_json::nlohmann_json Threads::Threads)
