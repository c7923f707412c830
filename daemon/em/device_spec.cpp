#include "em/device_spec.hpp"

namespace indigologd::em {

namespace {
bool replace_all(std::string& text, const std::string& from, const std::string& to) {
    bool replaced = false;
    for (std::size_t at = text.find(from); at != std::string::npos; at = text.find(from, at + to.size())) {
        text.replace(at, from.size(), to);
        replaced = true;
    }
    return replaced;
}
}  // namespace

std::string device_command_line(const DeviceSpec& spec, const std::string& host, unsigned short port) {
    std::string command = spec.command;
    const std::string p = std::to_string(port);
    const bool host_placed = replace_all(command, "{host}", host);
    const bool port_placed = replace_all(command, "{port}", p);
    if (host_placed || port_placed) return command;
    switch (spec.address_args) {
        case DeviceSpec::AddressArgs::none: break;
        case DeviceSpec::AddressArgs::legacy: command += " host=" + host + " port=" + p; break;
        case DeviceSpec::AddressArgs::modern: command += " --host " + host + " --port " + p; break;
    }
    return command;
}

}  // namespace indigologd::em
