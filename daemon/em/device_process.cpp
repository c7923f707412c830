#include "em/device_process.hpp"

#include <fcntl.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/resource.h>
#include <sys/syscall.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>
#include <thread>
#include <vector>

extern char** environ;

namespace indigologd::em {

namespace {

// The device's keeper: a small shell that runs the device's command line as
// its child, in the group of which it is the leader, and reports its exit
// status as its own. The kernel sends it SIGUSR1 when the thread that
// started it dies (PR_SET_PDEATHSIG, kept across exec), SIGKILL of the
// daemon included; it then stops the whole group: SIGTERM, half a second,
// SIGKILL. The group's SIGTERM of an orderly stop is for the device: the
// keeper stays to report how it ended. ($1 is the command line; the
// device's stdin is the keeper's, not the /dev/null of a background job.)
constexpr const char* kKeeper =
    "trap '' TERM\n"
    "trap 'kill -TERM 0 2>/dev/null; sleep 0.5; kill -KILL 0' USR1\n"
    "exec 3<&0\n"
    "(trap - TERM USR1; exec /bin/sh -c \"$1\" <&3 3<&-) &\n"
    "device=$!\n"
    "exec 3<&-\n"
    "while :; do\n"
    "  wait \"$device\"; status=$?\n"
    "  kill -0 \"$device\" 2>/dev/null || exit \"$status\"\n"
    "done\n";

void close_from(int first, int limit) {
#ifdef SYS_close_range
    if (syscall(SYS_close_range, first, ~0U, 0) == 0) return;
#endif
    for (int fd = first; fd < limit; ++fd) close(fd);
}

// Between fork and exec, in a copy of a multi-threaded process: only
// async-signal-safe calls, and no allocation.
[[noreturn]] void exec_keeper(pid_t parent, const char* const* argv, char* const* envp, bool inherit_stdin,
                              int fd_limit) {
    setpgid(0, 0);
    // Default dispositions and an empty mask: the daemon's signal setup
    // (SWI-Prolog's handlers, ignored SIGPIPE, blocked SIGINT/SIGTERM) is
    // not the device's business. Handlers reset at exec by themselves.
    struct sigaction dfl {};
    dfl.sa_handler = SIG_DFL;
    sigemptyset(&dfl.sa_mask);
    for (int sig = 1; sig < NSIG; ++sig)
        if (sig != SIGKILL && sig != SIGSTOP) sigaction(sig, &dfl, nullptr);
    sigset_t empty;
    sigemptyset(&empty);
    sigprocmask(SIG_SETMASK, &empty, nullptr);
    prctl(PR_SET_PDEATHSIG, SIGUSR1);
    // The parent may have died before the line above: then no signal comes.
    if (getppid() != parent) _exit(127);
    if (!inherit_stdin) {
        const int null = open("/dev/null", O_RDONLY);
        if (null >= 0 && null != 0) {
            dup2(null, 0);
            close(null);
        }
    }
    dup2(2, 1);
    // Nothing else of ours reaches the device: not the other devices'
    // connections (a dead device must show end of file), not the listening
    // ports, not the trace file.
    close_from(3, fd_limit);
    execve("/bin/sh", const_cast<char* const*>(argv), envp);
    _exit(127);
}

}  // namespace

std::unique_ptr<DeviceProcess> DeviceProcess::spawn(const std::string& command_line, bool inherit_stdin,
                                                    const std::string& token) {
    // All the memory the child needs is made here, before fork.
    std::string sh = "/bin/sh", dash_c = "-c", keeper = kKeeper, name = "indigologd-device", cmd = command_line;
    const char* argv[] = {sh.c_str(), dash_c.c_str(), keeper.c_str(), name.c_str(), cmd.c_str(), nullptr};
    const std::string prefix = std::string(kTokenVariable) + "=";
    std::vector<std::string> env_strings;
    for (char** e = environ; e && *e; ++e)
        if (std::strncmp(*e, prefix.c_str(), prefix.size()) != 0) env_strings.emplace_back(*e);
    if (!token.empty()) env_strings.push_back(prefix + token);
    std::vector<char*> envp;
    for (auto& s : env_strings) envp.push_back(s.data());
    envp.push_back(nullptr);
    rlimit files{};
    const int fd_limit = ::getrlimit(RLIMIT_NOFILE, &files) == 0 && files.rlim_cur != RLIM_INFINITY &&
                                 files.rlim_cur < 1048576
                             ? static_cast<int>(files.rlim_cur)
                             : 65536;
    const pid_t parent = ::getpid();

    const pid_t pid = ::fork();
    if (pid < 0) throw std::runtime_error("cannot start `" + command_line + "`: " + std::strerror(errno));
    if (pid == 0) exec_keeper(parent, argv, envp.data(), inherit_stdin, fd_limit);
    // Also here, so that a kill(-pid) right after spawn finds the group.
    ::setpgid(pid, pid);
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
        ::kill(-pid_, SIGKILL);  // the keeper is gone; leftovers in its group are not ours to keep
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
