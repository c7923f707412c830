#pragma once
// A device manager's command line. The EM passes its address either way the
// two generations did: `host=H port=P` (2002-2015, manual §5) or
// `--host H --port P` (2024-25); both are accepted, mixed with the device's
// own settings (`debug=1`, `--script FILE`).
#include <map>
#include <string>
#include <vector>

#include "wire/framing.hpp"

namespace indigologd::devices {

struct DeviceOptions {
    std::string host = "127.0.0.1";
    unsigned short port = 0;  // 0: not given
    std::string name;         // announced in the JSON hello; the device's default otherwise
    // What the device writes: unknown = the EM's own framing, as first seen.
    wire::Framing framing = wire::Framing::unknown;
    int debug = 0;
    // Every other `name=value`, `--name value` or `--flag` ("true").
    std::map<std::string, std::string> settings;
    std::vector<std::string> positional;

    std::string setting(const std::string& key, const std::string& fallback = {}) const;
    bool flag(const std::string& key) const;
};

// Throws std::invalid_argument naming the offending argument.
DeviceOptions parse_device_options(int argc, const char* const* argv);

}  // namespace indigologd::devices
