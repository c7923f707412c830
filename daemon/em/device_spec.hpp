#pragma once
// What the EM needs to know to start a device manager and talk to it.
#include <string>

#include "wire/framing.hpp"

namespace indigologd::em {

struct DeviceSpec {
    // How the EM address is given on the device's command line.
    enum class AddressArgs {
        none,    // the command already holds it (legacy load_device/3 built it)
        legacy,  // append ` host=H port=P` (manual §5, 2002-2015 devices)
        modern,  // append ` --host H --port P` (2024-25 devices)
    };

    std::string name;
    // A /bin/sh command line. Empty: someone else starts the device (a 2024-25
    // main file's own process_create/3, a test); the EM only awaits it.
    // `{host}` and `{port}` in it are replaced by the EM address, and then
    // nothing is appended.
    std::string command;
    AddressArgs address_args = AddressArgs::legacy;
    // What the EM writes until the device's own first bytes tell otherwise.
    wire::Framing framing = wire::Framing::legacy_term;
    // The secret a JSON device must show in its hello to be taken for this
    // one. Empty: the EM makes a fresh random one at each start and hands it
    // to the process it spawns (environment variable INDIGOLOGD_DEVICE_TOKEN).
    // Set it only for a device started elsewhere that has been given it.
    std::string token = std::string();
};

// The shell command that starts `spec` with the EM at host:port.
std::string device_command_line(const DeviceSpec& spec, const std::string& host, unsigned short port);

}  // namespace indigologd::em
