#include "broker/broker_config.hpp"

#include <cstdlib>

namespace indigologd::broker {

bool parse_broker_address(const std::string& text, BrokerConfig& config, std::string& why) {
    std::string host = text;
    std::string port;
    if (!text.empty() && text.front() == '[') {
        const std::size_t close = text.find(']');
        if (close == std::string::npos) {
            why = "unclosed [ in `" + text + "`";
            return false;
        }
        host = text.substr(1, close - 1);
        if (close + 1 < text.size()) {
            if (text[close + 1] != ':') {
                why = "expected HOST:PORT, not `" + text + "`";
                return false;
            }
            port = text.substr(close + 2);
        }
    } else if (const std::size_t colon = text.rfind(':'); colon != std::string::npos) {
        host = text.substr(0, colon);
        port = text.substr(colon + 1);
    }
    if (host.empty()) {
        why = "no host in `" + text + "`";
        return false;
    }
    unsigned long number = 1883;
    if (!port.empty() || text.find(':') != std::string::npos) {
        char* end = nullptr;
        number = port.empty() ? 0 : std::strtoul(port.c_str(), &end, 10);
        if (port.empty() || *end != '\0' || number == 0 || number > 65535) {
            why = "the port of `" + text + "` is not a number from 1 to 65535";
            return false;
        }
    }
    config.host = host;
    config.port = static_cast<unsigned short>(number);
    return true;
}

std::string agent_name_problem(const std::string& name) {
    if (name.empty()) return "it is empty";
    if (name.size() > 200) return "it is longer than 200 bytes";
    for (unsigned char c : name) {
        if (c == '/' || c == '+' || c == '#') return "it has a `/`, `+` or `#` (it is one topic level)";
        if (c < 0x20 || c == 0x7f) return "it has a control character";
    }
    return {};
}

}  // namespace indigologd::broker
