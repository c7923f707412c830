cmake_minimum_required(VERSION 3.16)
project(indigologd VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo)
endif()
add_compile_options(-Wall -Wextra)

# CI's second build (scripts/test-asan.sh, in build-asan/): everything under
# AddressSanitizer and UndefinedBehaviorSanitizer; an undefined behaviour is
# an error, not a warning. Benchmarks are not built then.
option(INDIGOLOGD_SANITIZE "Build with -fsanitize=address,undefined" OFF)
if(INDIGOLOGD_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(SWIPL CONFIG REQUIRED)          # swipl::libswipl
find_package(Boost 1.74 REQUIRED)            # header-only Asio
find_package(nlohmann_json 3.10 REQUIRED)
find_package(CLI11 CONFIG REQUIRED)
find_package(Threads REQUIRED)
find_package(GTest REQUIRED)
find_package(benchmark QUIET)

# Where the daemon finds its Prolog sources at run time (overridable with
# INDIGOLOGD_HOME); the build tree runs against the source tree.
set(INDIGOLOGD_PROLOG_DIR "${CMAKE_SOURCE_DIR}/prolog")

enable_testing()
add_subdirectory(daemon)
add_subdirectory(devices)
add_subdirectory(tests)
