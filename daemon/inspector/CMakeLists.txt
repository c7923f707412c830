# The inspector (docs/inspector.md): an HTTP server on loopback with a JSON
# API and a single-page view of the running agent. Knows no Prolog and no
# cycle: the cycle publishes snapshots to its SnapshotBoard, the trace writer
# feeds its RecordRing, and the daemon answers events and control requests
# through an InspectorBackend.
file(GLOB INDIGOLOG_INSPECTOR_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
file(GLOB INDIGOLOG_INSPECTOR_WEB CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/web/*)
set(INSPECTOR_ASSETS ${CMAKE_CURRENT_BINARY_DIR}/web_assets_data.cpp)
add_custom_command(
    OUTPUT ${INSPECTOR_ASSETS}
    COMMAND ${CMAKE_COMMAND} -DDIR=${CMAKE_CURRENT_SOURCE_DIR}/web -DOUT=${INSPECTOR_ASSETS}
            -P ${CMAKE_CURRENT_SOURCE_DIR}/embed_web.cmake
    DEPENDS ${INDIGOLOG_INSPECTOR_WEB} ${CMAKE_CURRENT_SOURCE_DIR}/embed_web.cmake
    COMMENT "Embedding the inspector's web page")
add_library(indigolog_inspector STATIC ${INDIGOLOG_INSPECTOR_SOURCES} ${INSPECTOR_ASSETS})
target_include_directories(indigolog_inspector PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(indigolog_inspector PUBLIC indigolog_wire Boost::headers
                      nlohmann_json::nlohmann_json Threads::Threads)
