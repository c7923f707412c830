# The MQTT broker connection (--mqtt): one network thread driving
# libmosquitto, the bounded queue of publications, topic filters, the `mqtt`
# device that publishes actions. Knows no Prolog, no cycle: messages that
# arrive go to a BrokerClient::MessageHandler (the cycle's).
find_package(PkgConfig REQUIRED)
pkg_check_modules(MOSQUITTO REQUIRED IMPORTED_TARGET libmosquitto)
file(GLOB INDIGOLOG_BROKER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(indigolog_broker STATIC ${INDIGOLOG_BROKER_SOURCES})
target_include_directories(indigolog_broker PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(indigolog_broker PUBLIC indigolog_em indigolog_wire PkgConfig::MOSQUITTO
                      nlohmann_json::nlohmann_json Threads::Threads)
