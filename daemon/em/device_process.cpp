#include "em/device_process.hpp"

#include <fcntl.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/resource.h>
#include <sys/syscall.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>
#include <thread>
#include <vector>

extern char** environ;

namespace indigologd::em {

namespace {

// Everything between fork and exec runs in a copy of a multi-threaded
// process: only async-signal-safe calls, and no allocation.

// The signal the kernel sends the keeper when its parent thread dies.
constexpr int kParentDied = SIGUSR1;
volatile sig_atomic_t g_parent_died = 0;

void note_parent_died(int) { g_parent_died = 1; }

void sleep_ms(long ms) {
    timespec t{ms / 1000, (ms % 1000) * 1000000L};
    while (nanosleep(&t, &t) != 0 && errno == EINTR) {
    }
}

void close_from(int first, int limit) {
#ifdef SYS_close_range
    if (syscall(SYS_close_range, first, ~0U, 0) == 0) return;
#endif
    for (int fd = first; fd < limit; ++fd) close(fd);
}

void default_signals() {
    struct sigaction dfl {};
    dfl.sa_handler = SIG_DFL;
    sigemptyset(&dfl.sa_mask);
    for (int sig = 1; sig < NSIG; ++sig) {
        if (sig == SIGKILL || sig == SIGSTOP) continue;
        sigaction(sig, &dfl, nullptr);  // fails harmlessly for the ones that cannot be set
    }
    sigset_t empty;
    sigemptyset(&empty);
    sigprocmask(SIG_SETMASK, &empty, nullptr);
}

// The keeper: stops the group when the daemon dies, mirrors the shell's end.
[[noreturn]] void keeper(pid_t parent, const char* const* argv, char* const* envp, bool inherit_stdin, int fd_limit) {
    setpgid(0, 0);
    default_signals();
    struct sigaction on_death {};
    on_death.sa_handler = note_parent_died;
    sigemptyset(&on_death.sa_mask);
    sigaction(kParentDied, &on_death, nullptr);
    // The group's SIGTERM (an orderly stop) is for the device: the keeper
    // stays to report how it ended.
    struct sigaction ignore {};
    ignore.sa_handler = SIG_IGN;
    sigemptyset(&ignore.sa_mask);
    sigaction(SIGTERM, &ignore, nullptr);
    prctl(PR_SET_PDEATHSIG, kParentDied);
    // The parent may have died before the line above: then no signal comes.
    if (getppid() != parent) g_parent_died = 1;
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

    const pid_t shell = g_parent_died ? -1 : fork();
    if (shell == 0) {
        struct sigaction dfl {};
        dfl.sa_handler = SIG_DFL;
        sigemptyset(&dfl.sa_mask);
        sigaction(SIGTERM, &dfl, nullptr);
        sigaction(kParentDied, &dfl, nullptr);
        execve("/bin/sh", const_cast<char* const*>(argv), envp);
        _exit(127);
    }
    if (shell < 0) _exit(127);
    for (;;) {
        int status = 0;
        const pid_t r = waitpid(shell, &status, 0);
        if (r == shell) {
            if (WIFEXITED(status)) _exit(WEXITSTATUS(status));
            const int sig = WIFSIGNALED(status) ? WTERMSIG(status) : SIGKILL;
            kill(0, SIGKILL == sig ? SIGKILL : SIGTERM);  // what the shell left behind
            struct sigaction dfl {};
            dfl.sa_handler = SIG_DFL;
            sigemptyset(&dfl.sa_mask);
            sigaction(sig, &dfl, nullptr);
            kill(getpid(), sig);
            _exit(128 + sig);
        }
        if (r < 0 && errno != EINTR) _exit(127);
        if (g_parent_died) {
            // The daemon is gone: nobody will send terminate. SIGTERM to the
            // group, half a second to go, then SIGKILL (the keeper included).
            kill(0, SIGTERM);
            for (int i = 0; i < 50; ++i) {
                if (waitpid(shell, &status, WNOHANG) == shell) break;
                sleep_ms(10);
            }
            kill(0, SIGKILL);
            _exit(137);
        }
    }
}

}  // namespace

std::unique_ptr<DeviceProcess> DeviceProcess::spawn(const std::string& command_line, bool inherit_stdin,
                                                    const std::string& token) {
    // All the memory the child needs is made here, before fork.
    std::string sh = "/bin/sh", dash_c = "-c", cmd = command_line;
    const char* argv[] = {sh.c_str(), dash_c.c_str(), cmd.c_str(), nullptr};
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
    if (pid == 0) keeper(parent, argv, envp.data(), inherit_stdin, fd_limit);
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
