#include "broker/topic_filter.hpp"

#include <mosquitto.h>

namespace indigologd::broker {

namespace {

// MQTT topics are at most 65535 bytes of UTF-8 without NUL.
std::string common_problem(std::string_view text) {
    if (text.empty()) return "empty";
    if (text.size() > 65535) return "longer than 65535 bytes";
    if (text.find('\0') != std::string_view::npos) return "contains a NUL byte";
    if (mosquitto_validate_utf8(text.data(), static_cast<int>(text.size())) != MOSQ_ERR_SUCCESS)
        return "not valid UTF-8";
    return {};
}

}  // namespace

std::string filter_problem(std::string_view filter) {
    if (std::string why = common_problem(filter); !why.empty()) return why;
    const std::string text(filter);
    if (mosquitto_sub_topic_check(text.c_str()) != MOSQ_ERR_SUCCESS)
        return "a wildcard (+ or #) must be a whole level, and # the last one";
    return {};
}

std::string topic_problem(std::string_view topic) {
    if (std::string why = common_problem(topic); !why.empty()) return why;
    const std::string text(topic);
    if (mosquitto_pub_topic_check(text.c_str()) != MOSQ_ERR_SUCCESS)
        return "a topic to publish on has no wildcard (+ or #)";
    return {};
}

bool topic_matches(std::string_view filter, std::string_view topic) {
    if (!filter_problem(filter).empty() || !topic_problem(topic).empty()) return false;
    const std::string f(filter), t(topic);
    bool result = false;
    if (mosquitto_topic_matches_sub(f.c_str(), t.c_str(), &result) != MOSQ_ERR_SUCCESS) return false;
    return result;
}

}  // namespace indigologd::broker
