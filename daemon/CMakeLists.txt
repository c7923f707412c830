# The environment manager: sockets, framing, devices. Knows no Prolog, no cycle.
add_subdirectory(em)

# Engine layer, cycle and trace: the daemon's library (unit tests link it too).
file(GLOB INDIGOLOG_CORE_SOURCES CONFIGURE_DEPENDS
     ${CMAKE_CURRENT_SOURCE_DIR}/prolog/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/cycle/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/trace/*.cpp)
add_library(indigolog_core STATIC ${INDIGOLOG_CORE_SOURCES})
target_include_directories(indigolog_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(indigolog_core PUBLIC
    INDIGOLOGD_PROLOG_DIR="${INDIGOLOGD_PROLOG_DIR}"
    INDIGOLOGD_VERSION="${PROJECT_VERSION}")
target_link_libraries(indigolog_core PUBLIC indigolog_em swipl::libswipl
                      nlohmann_json::nlohmann_json Threads::Threads)

add_executable(indigologd main.cpp)
target_link_libraries(indigologd PRIVATE indigolog_core CLI11::CLI11)
# The executable sits at the top of the build tree: build/indigologd.
set_target_properties(indigologd PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
