# Benchmarks: every tests/bench/*_bench.cpp is one executable linking the
# daemon's library (scripts/bench.sh runs them and collects their figures).
file(GLOB BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_bench.cpp)
foreach(source ${BENCH_SOURCES})
  get_filename_component(name ${source} NAME_WE)
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE indigolog_core)
  target_compile_definitions(${name} PRIVATE TEST_BINARY_DIR="${CMAKE_BINARY_DIR}")
endforeach()
