# Separate parts, none of which knows Prolog or the cycle: the wire formats
# (shared with devices/sdk), the environment manager (devices), the
# exogenous port, the MQTT broker connection.
add_subdirectory(wire)
add_subdirectory(em)
add_subdirectory(exog)
add_subdirectory(broker)
add_subdirectory(inspector)

# Engine layer, cycle and trace: the daemon's library (unit tests link it too).
file(GLOB INDIGOLOG_CORE_SOURCES CONFIGURE_DEPENDS
     ${CMAKE_CURRENT_SOURCE_DIR}/prolog/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/cycle/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/trace/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/journal/*.cpp)
add_library(indigolog_core STATIC ${INDIGOLOG_CORE_SOURCES})
target_include_directories(indigolog_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(indigolog_core PUBLIC
    INDIGOLOGD_PROLOG_DIR="${INDIGOLOGD_PROLOG_DIR}"
    INDIGOLOGD_VERSION="${PROJECT_VERSION}")
# indigologd's own Prolog compiled into a saved state (build tree only,
# never written beside the sources): the daemon maps it at start instead of
# compiling the sources, while it is newer than all of them
# (prolog::Runtime, docs/performance.md "Start-up").
file(GLOB_RECURSE INDIGOLOGD_PROLOG_SOURCES CONFIGURE_DEPENDS ${INDIGOLOGD_PROLOG_DIR}/*.pl)
set(INDIGOLOGD_STATE_FILE "${CMAKE_BINARY_DIR}/indigologd.state")
add_custom_command(OUTPUT ${INDIGOLOGD_STATE_FILE}
    COMMAND swipl -q --no-packs
            -g "indigologd_save_state:save_indigologd_state('${INDIGOLOGD_PROLOG_DIR}/indigologd.pl', '${INDIGOLOGD_STATE_FILE}')"
            -t halt ${CMAKE_CURRENT_SOURCE_DIR}/prolog/save_state.pl
    DEPENDS ${INDIGOLOGD_PROLOG_SOURCES} ${CMAKE_CURRENT_SOURCE_DIR}/prolog/save_state.pl
    COMMENT "Saving indigologd's Prolog state" VERBATIM)
add_custom_target(indigologd_state ALL DEPENDS ${INDIGOLOGD_STATE_FILE})
target_compile_definitions(indigolog_core PUBLIC INDIGOLOGD_STATE_FILE="${INDIGOLOGD_STATE_FILE}")
add_dependencies(indigolog_core indigologd_state)
target_link_libraries(indigolog_core PUBLIC indigolog_em indigolog_exog indigolog_broker indigolog_inspector swipl::libswipl
                      nlohmann_json::nlohmann_json Threads::Threads)

# The commit the daemon was configured from, for --version ("unknown" outside git).
execute_process(COMMAND git -C ${CMAKE_SOURCE_DIR} rev-parse --short=12 HEAD
                OUTPUT_VARIABLE INDIGOLOGD_COMMIT OUTPUT_STRIP_TRAILING_WHITESPACE
                ERROR_QUIET RESULT_VARIABLE git_result)
if(NOT git_result EQUAL 0 OR INDIGOLOGD_COMMIT STREQUAL "")
  set(INDIGOLOGD_COMMIT "unknown")
endif()

add_executable(indigologd main.cpp)
target_link_libraries(indigologd PRIVATE indigolog_core CLI11::CLI11)
target_compile_definitions(indigologd PRIVATE INDIGOLOGD_COMMIT="${INDIGOLOGD_COMMIT}")
install(TARGETS indigologd RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
# The executable sits at the top of the build tree: build/indigologd.
set_target_properties(indigologd PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
