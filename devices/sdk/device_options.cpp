#include "indigolog_device/device_options.hpp"

#include <cstdlib>
#include <stdexcept>

namespace indigologd::devices {

namespace {

unsigned short parse_port(const std::string& text) {
    std::size_t used = 0;
    long value = -1;
    try {
        value = std::stol(text, &used);
    } catch (const std::exception&) {
        used = 0;
    }
    if (used != text.size() || value <= 0 || value > 65535)
        throw std::invalid_argument("port must be a number from 1 to 65535, not `" + text + "`");
    return static_cast<unsigned short>(value);
}

wire::Framing parse_framing(const std::string& text) {
    if (text == "json") return wire::Framing::json_lines;
    if (text == "legacy") return wire::Framing::legacy_term;
    if (text == "term") return wire::Framing::modern_term;
    if (text == "auto") return wire::Framing::unknown;
    throw std::invalid_argument("framing must be json, legacy, term or auto, not `" + text + "`");
}

void apply(DeviceOptions& o, const std::string& key, const std::string& value) {
    if (key == "host") o.host = value;
    else if (key == "port") o.port = parse_port(value);
    else if (key == "name") o.name = value;
    else if (key == "framing") o.framing = parse_framing(value);
    else if (key == "json") o.framing = wire::Framing::json_lines;
    else if (key == "debug") o.debug = value == "true" ? 1 : std::atoi(value.c_str());
    else o.settings[key] = value;
}

}  // namespace

std::string DeviceOptions::setting(const std::string& key, const std::string& fallback) const {
    const auto it = settings.find(key);
    return it == settings.end() ? fallback : it->second;
}

bool DeviceOptions::flag(const std::string& key) const {
    const auto it = settings.find(key);
    return it != settings.end() && it->second != "false" && it->second != "0";
}

DeviceOptions parse_device_options(int argc, const char* const* argv) {
    DeviceOptions o;
    for (int i = 1; i < argc; ++i) {
        const std::string arg = argv[i];
        if (arg.rfind("--", 0) == 0 && arg.size() > 2) {
            std::string key = arg.substr(2);
            const std::size_t eq = key.find('=');
            if (eq != std::string::npos) {
                apply(o, key.substr(0, eq), key.substr(eq + 1));
            } else if (key == "json") {
                apply(o, key, "true");
            } else if (i + 1 < argc && std::string(argv[i + 1]).rfind("--", 0) != 0) {
                apply(o, key, argv[++i]);
            } else {
                if (key == "host" || key == "port") throw std::invalid_argument("--" + key + " needs a value");
                apply(o, key, "true");
            }
        } else if (const std::size_t eq = arg.find('='); eq != std::string::npos && eq > 0) {
            apply(o, arg.substr(0, eq), arg.substr(eq + 1));
        } else {
            o.positional.push_back(arg);
        }
    }
    return o;
}

}  // namespace indigologd::devices
