# Benchmarks: every tests/bench/*_bench.cpp is one executable linking the
# daemon's library (scripts/bench.sh runs them and collects their figures).
file(GLOB BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_bench.cpp)
foreach(source ${BENCH_SOURCES})
  get_filename_component(name ${source} NAME_WE)
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE indigolog_core)
  target_compile_definitions(${name} PRIVATE TEST_BINARY_DIR="${CMAKE_BINARY_DIR}" TEST_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
endforeach()

# em_roundtrip_bench drives the simulator device as a child process.
if(TARGET em_roundtrip_bench AND TARGET indigolog-simulator)
  add_dependencies(em_roundtrip_bench indigolog-simulator)
endif()

# The reaction benchmark's device (tests/bench/reaction.sh): stamps each order.
add_executable(reaction_device reaction_device.cpp)
target_link_libraries(reaction_device PRIVATE indigolog_device_sdk)

# The reaction benchmark's floor (mode relay): the same client and stamping
# with a relay that does no reasoning.
add_executable(reaction_relay reaction_relay.cpp)
