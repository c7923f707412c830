cmake_minimum_required(VERSION 3.16)
project(indigologd VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "Agent daemon that runs IndiGolog programs online against devices")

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
include(GNUInstallDirs)

# Where the daemon finds its Prolog sources at run time (overridable with
# INDIGOLOGD_HOME); the build tree runs against the source tree.
set(INDIGOLOGD_PROLOG_DIR "${CMAKE_SOURCE_DIR}/prolog")

enable_testing()
add_subdirectory(daemon)
add_subdirectory(devices)
add_subdirectory(tests)

# Installed layout (relocatable: the daemon finds share/indigologd/prolog
# beside its bin/ folder, see prolog::Runtime::prolog_dir).
install(DIRECTORY prolog/ DESTINATION ${CMAKE_INSTALL_DATADIR}/indigologd/prolog
        FILES_MATCHING PATTERN "*.pl")
install(DIRECTORY domains/ DESTINATION ${CMAKE_INSTALL_DATADIR}/indigologd/domains)
install(DIRECTORY docs/ DESTINATION ${CMAKE_INSTALL_DOCDIR}
        PATTERN "indigologd.1" EXCLUDE PATTERN "*.service.in" EXCLUDE)
install(FILES README.md LICENSE CHANGELOG.md DESTINATION ${CMAKE_INSTALL_DOCDIR})
install(FILES docs/indigologd.1 DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)
# One unit instance per application: indigologd@NAME.service.
configure_file(docs/indigologd@.service.in indigologd@.service @ONLY)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/indigologd@.service
        DESTINATION lib/systemd/system)

# cpack -G DEB in the build tree makes a Debian package of the install.
set(CPACK_PACKAGE_NAME indigologd)
set(CPACK_PACKAGE_VENDOR "indigologd developers")
set(CPACK_PACKAGE_CONTACT "indigologd developers <indigologd@localhost>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "${PROJECT_DESCRIPTION}")
set(CPACK_RESOURCE_FILE_LICENSE ${CMAKE_CURRENT_SOURCE_DIR}/LICENSE)
set(CPACK_GENERATOR DEB)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION misc)
set(CPACK_DEBIAN_PACKAGE_DEPENDS "swi-prolog-nox (>= 9.0), libc6, libstdc++6")
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
include(CPack)
