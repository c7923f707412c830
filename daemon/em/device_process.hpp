#pragma once
// One device manager running as a child process: started through /bin/sh
// (legacy commands are shell lines), in its own process group so that the
// shell and whatever it starts are stopped together, and always reaped.
#include <sys/types.h>

#include <chrono>
#include <memory>
#include <mutex>
#include <string>

namespace indigologd::em {

class DeviceProcess {
public:
    // Starts `/bin/sh -c command_line`. The child's stdout goes to our
    // stderr (our stdout may carry the trace); its stdin is /dev/null unless
    // `inherit_stdin`. Throws std::runtime_error when the spawn fails.
    static std::unique_ptr<DeviceProcess> spawn(const std::string& command_line, bool inherit_stdin);

    ~DeviceProcess();  // stops (without grace) and reaps a child still running
    DeviceProcess(const DeviceProcess&) = delete;
    DeviceProcess& operator=(const DeviceProcess&) = delete;

    pid_t pid() const { return pid_; }
    // Reaps the child if it has exited; never blocks. True once it has.
    bool poll_exited();
    // "exited with status 3", "killed by signal 9"; empty while running.
    std::string exit_description();
    // Waits up to `limit` for the child to exit by itself; true if it did.
    bool wait_exit(std::chrono::milliseconds limit);
    // SIGTERM to the group, up to `grace` for it to exit, then SIGKILL; reaps.
    void stop(std::chrono::milliseconds grace);

private:
    explicit DeviceProcess(pid_t pid) : pid_(pid) {}
    bool poll_locked();

    std::mutex mutex_;
    pid_t pid_;
    bool exited_ = false;
    int status_ = 0;
};

}  // namespace indigologd::em
