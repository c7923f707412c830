#pragma once
// One device manager running as a child process: started through /bin/sh
// (legacy commands are shell lines), in its own process group so that the
// shell and whatever it starts are stopped together, and always reaped.
//
// The child is a small keeper shell that runs the command line as its own
// child in the same group. It exists so that the group does not outlive the
// daemon: the kernel tells the keeper when the thread that started it dies
// (PR_SET_PDEATHSIG, also after SIGKILL of the daemon), and the keeper then
// stops the whole group (SIGTERM, half a second, SIGKILL). Its exit status
// is the command's (a device killed by signal N shows as status 128+N).
// Being a background job of the keeper, the device ignores SIGINT and
// SIGQUIT (POSIX shells do that); it is stopped with SIGTERM and SIGKILL.
#include <sys/types.h>

#include <chrono>
#include <memory>
#include <mutex>
#include <string>

namespace indigologd::em {

class DeviceProcess {
public:
    // The environment variable that carries the device's one-time secret
    // (/proc/PID/environ is readable by the owner only; a command line is
    // readable by every local user).
    static constexpr const char* kTokenVariable = "INDIGOLOGD_DEVICE_TOKEN";

    // Starts `/bin/sh -c command_line`. The child's stdout goes to our
    // stderr (our stdout may carry the trace); its stdin is /dev/null unless
    // `inherit_stdin`. A non-empty `token` is put in the child's environment
    // as kTokenVariable (and an inherited one is removed either way).
    // Throws std::runtime_error when the spawn fails. The child is tied to
    // the calling thread's life (PR_SET_PDEATHSIG: the kernel signals it when
    // that thread ends, not only the process): call from a thread that lives
    // as long as the device should (the EM uses its own io thread).
    static std::unique_ptr<DeviceProcess> spawn(const std::string& command_line, bool inherit_stdin,
                                                const std::string& token = {});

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
