#include "em/device_process.hpp"

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>
#include <thread>

extern char** environ;

namespace indigologd::em {

std::unique_ptr<DeviceProcess> DeviceProcess::spawn(const std::string& command_line, bool inherit_stdin) {
    posix_spawn_file_actions_t actions;
    posix_spawnattr_t attr;
    posix_spawn_file_actions_init(&actions);
    posix_spawnattr_init(&attr);
    if (!inherit_stdin) posix_spawn_file_actions_addopen(&actions, 0, "/dev/null", O_RDONLY, 0);
    posix_spawn_file_actions_adddup2(&actions, 2, 1);
#if defined(__GLIBC__) && (__GLIBC__ > 2 || (__GLIBC__ == 2 && __GLIBC_MINOR__ >= 34))
    // Nothing else of ours reaches the device: not the other devices'
    // connections (a dead device must show end of file), not the listening
    // ports, not the trace file.
    posix_spawn_file_actions_addclosefrom_np(&actions, 3);
#endif
    // Own process group (pgid = pid), default dispositions and an empty mask:
    // the daemon's signal setup (SWI-Prolog's, ignored SIGPIPE) is not the
    // device's business.
    sigset_t defaults, empty;
    sigemptyset(&empty);
    sigemptyset(&defaults);
    for (int sig : {SIGPIPE, SIGINT, SIGTERM, SIGHUP, SIGQUIT, SIGCHLD, SIGUSR1, SIGUSR2})
        sigaddset(&defaults, sig);
    posix_spawnattr_setpgroup(&attr, 0);
    posix_spawnattr_setsigdefault(&attr, &defaults);
    posix_spawnattr_setsigmask(&attr, &empty);
    posix_spawnattr_setflags(&attr, POSIX_SPAWN_SETPGROUP | POSIX_SPAWN_SETSIGDEF | POSIX_SPAWN_SETSIGMASK);

    std::string sh = "/bin/sh", dash_c = "-c", cmd = command_line;
    char* argv[] = {sh.data(), dash_c.data(), cmd.data(), nullptr};
    pid_t pid = 0;
    const int rc = posix_spawn(&pid, "/bin/sh", &actions, &attr, argv, environ);
    posix_spawn_file_actions_destroy(&actions);
    posix_spawnattr_destroy(&attr);
    if (rc != 0) throw std::runtime_error("cannot start `" + command_line + "`: " + std::strerror(rc));
    return std::unique_ptr<DeviceProcess>(new DeviceProcess(pid));
}

DeviceProcess::~DeviceProcess() { stop(std::chrono::milliseconds(0)); }

bool DeviceProcess::poll_locked() {
    if (exited_) return true;
    int status = 0;
    const pid_t r = ::waitpid(pid_, &status, WNOHANG);
    if (r == pid_) {
        exited_ = true;
        status_ = status;
    } else if (r < 0 && errno == ECHILD) {
        exited_ = true;  // reaped by someone else: nothing left to wait for
        status_ = 0;
    }
    return exited_;
}

bool DeviceProcess::poll_exited() {
    std::lock_guard<std::mutex> lock(mutex_);
    return poll_locked();
}

std::string DeviceProcess::exit_description() {
    std::lock_guard<std::mutex> lock(mutex_);
    if (!poll_locked()) return {};
    if (WIFEXITED(status_)) return "exited with status " + std::to_string(WEXITSTATUS(status_));
    if (WIFSIGNALED(status_)) return "killed by signal " + std::to_string(WTERMSIG(status_));
    return "ended";
}

bool DeviceProcess::wait_exit(std::chrono::milliseconds limit) {
    const auto deadline = std::chrono::steady_clock::now() + limit;
    for (;;) {
        {
            std::lock_guard<std::mutex> lock(mutex_);
            if (poll_locked()) return true;
        }
        if (std::chrono::steady_clock::now() >= deadline) return false;
        std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
}

void DeviceProcess::stop(std::chrono::milliseconds grace) {
    std::lock_guard<std::mutex> lock(mutex_);
    if (poll_locked()) {
        ::kill(-pid_, SIGKILL);  // the shell is gone; leftovers in its group are not ours to keep
        return;
    }
    if (grace.count() > 0) {
        ::kill(-pid_, SIGTERM);
        const auto deadline = std::chrono::steady_clock::now() + grace;
        while (std::chrono::steady_clock::now() < deadline) {
            if (poll_locked()) break;
            std::this_thread::sleep_for(std::chrono::milliseconds(5));
        }
    }
    ::kill(-pid_, SIGKILL);
    if (!exited_) {
        int status = 0;
        if (::waitpid(pid_, &status, 0) == pid_) status_ = status;
        exited_ = true;
    }
}

}  // namespace indigologd::em
