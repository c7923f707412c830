#pragma once
// The device side of the EM protocol (docs/devices.md): connect to the EM,
// serve its execute orders with a handler, report exogenous events, stop on
// `terminate` or end of file. Speaks the EM's framing by default (the first
// bytes it gets tell which), or the one the options force; in JSON it first
// says hello with its name and the secret the EM gave it. Started by the EM
// (INDIGOLOGD_DEVICE_TOKEN set) and with no framing forced, it speaks JSON. Blocking sockets: a device manager is a small
// program and its other inputs (stdin, timers) run on threads of its own.
#include <functional>
#include <mutex>
#include <string>

#include "indigolog_device/device_options.hpp"

namespace indigologd::devices {

struct ActionRequest {
    long number = 0;
    std::string code;  // the low-level code, term text
    bool sensing = false;
};

class DeviceClient {
public:
    // The environment variable in which the EM hands a device it starts its
    // one-time secret (shown in the JSON hello).
    static constexpr const char* kTokenVariable = "INDIGOLOGD_DEVICE_TOKEN";

    // Returns the outcome as term text; "failed" when the action failed.
    using ExecuteHandler = std::function<std::string(const ActionRequest&)>;

    DeviceClient(DeviceOptions options, std::string default_name);
    ~DeviceClient();
    DeviceClient(const DeviceClient&) = delete;
    DeviceClient& operator=(const DeviceClient&) = delete;

    void on_execute(ExecuteHandler handler) { handler_ = std::move(handler); }
    // Called after an action's outcome has been sent (exogenous events that
    // an action causes belong after its outcome on the wire).
    void on_executed(std::function<void(const ActionRequest&, const std::string& outcome)> hook) {
        executed_hook_ = std::move(hook);
    }

    // Throws std::runtime_error when the EM cannot be reached.
    void connect();
    // Thread-safe; `code` is term text (`on(3)`). False once disconnected.
    bool report_exog(const std::string& code);
    // Serves orders until `terminate` (returns 0) or end of file or a
    // broken stream (returns 1).
    int run();

    const DeviceOptions& options() const { return options_; }
    const std::string& name() const { return name_; }

private:
    bool send(const wire::Message& message);
    wire::Framing write_framing() const;

    DeviceOptions options_;
    std::string name_;
    std::string token_;  // from INDIGOLOGD_DEVICE_TOKEN; empty when not started by the EM
    ExecuteHandler handler_;
    std::function<void(const ActionRequest&, const std::string&)> executed_hook_;
    int fd_ = -1;
    std::mutex write_mutex_;
    wire::Framing em_framing_ = wire::Framing::unknown;  // as detected from the EM's bytes
};

}  // namespace indigologd::devices
