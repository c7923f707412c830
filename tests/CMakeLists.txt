# Unit tests: one GoogleTest executable per folder of tests/unit (em, prolog, cycle, ...).
include(GoogleTest)
file(GLOB UNIT_DIRS LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/unit/*)
foreach(dir ${UNIT_DIRS})
  if(IS_DIRECTORY ${dir})
    get_filename_component(name ${dir} NAME)
    file(GLOB_RECURSE srcs CONFIGURE_DEPENDS ${dir}/*.cpp)
    if(srcs)
      add_executable(unit_${name} ${srcs})
      target_link_libraries(unit_${name} PRIVATE indigolog_core GTest::gtest_main)
      target_compile_definitions(unit_${name} PRIVATE
          TEST_SOURCE_DIR="${CMAKE_SOURCE_DIR}" TEST_BINARY_DIR="${CMAKE_BINARY_DIR}")
      if(EXISTS ${dir}/extra.cmake)
        include(${dir}/extra.cmake)
      endif()
      gtest_discover_tests(unit_${name} TEST_PREFIX "${name}." DISCOVERY_TIMEOUT 30
                           PROPERTIES TIMEOUT 120)
    endif()
  endif()
endforeach()

# Prolog tests: every tests/prolog/**/test_*.pl is a plunit file, one ctest each.
find_program(SWIPL_EXE swipl REQUIRED)
file(GLOB_RECURSE PLUNIT_FILES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/prolog/test_*.pl)
foreach(file ${PLUNIT_FILES})
  file(RELATIVE_PATH rel ${CMAKE_CURRENT_SOURCE_DIR}/prolog ${file})
  string(REGEX REPLACE "\\.pl$" "" rel ${rel})
  add_test(NAME prolog.${rel}
           COMMAND ${SWIPL_EXE} -q -g "run_tests" -t halt ${file}
           WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
  set_tests_properties(prolog.${rel} PROPERTIES TIMEOUT 300)
endforeach()

# End-to-end tests: every tests/e2e/**/*.sh starts the real daemon (and devices, nc).
file(GLOB_RECURSE E2E_SCRIPTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/e2e/*.sh)
list(FILTER E2E_SCRIPTS EXCLUDE REGEX "/lib/")
foreach(script ${E2E_SCRIPTS})
  file(RELATIVE_PATH rel ${CMAKE_CURRENT_SOURCE_DIR}/e2e ${script})
  string(REGEX REPLACE "\\.sh$" "" rel ${rel})
  add_test(NAME e2e.${rel} COMMAND bash ${script} WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
  # Exit 77: skipped (a test whose tool is absent says so, e.g. no chromium).
  set_tests_properties(e2e.${rel} PROPERTIES TIMEOUT 300 SKIP_RETURN_CODE 77
      ENVIRONMENT "INDIGOLOGD=${CMAKE_BINARY_DIR}/indigologd;BUILD_DIR=${CMAKE_BINARY_DIR};SOURCE_DIR=${CMAKE_SOURCE_DIR}")
endforeach()

# Benchmarks measure the optimised build only: not under the sanitizers.
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/bench/CMakeLists.txt AND NOT INDIGOLOGD_SANITIZE)
  add_subdirectory(bench)
endif()
