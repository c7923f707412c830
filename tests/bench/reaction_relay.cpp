// reaction_relay: the reaction benchmark's floor (tests/bench/reaction.sh,
// mode `relay`). The same client and the same stamping as against the
// daemon, with nothing in between that thinks: one thread reads a line
// `ping(N)` from the client's TCP connection and writes `pong(N)` on a
// loopback TCP connection to a second process, which stamps the moment it
// reads it (CLOCK_MONOTONIC), as reaction_device does; the relay then
// answers the client `ok`, as the port does.
//
//   reaction_relay PORT STAMPS_FILE     (runs until the client disconnects)
#include <arpa/inet.h>
#include <fcntl.h>
#include <netinet/in.h>
#include <netinet/tcp.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <string>

namespace {

int listen_on(int port) {
    const int fd = ::socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC, 0);
    const int on = 1;
    ::setsockopt(fd, SOL_SOCKET, SO_REUSEADDR, &on, sizeof on);
    sockaddr_in address{};
    address.sin_family = AF_INET;
    address.sin_port = htons(static_cast<uint16_t>(port));
    address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    if (::bind(fd, reinterpret_cast<sockaddr*>(&address), sizeof address) != 0 || ::listen(fd, 4) != 0) {
        std::perror("reaction_relay: listen");
        std::exit(2);
    }
    return fd;
}

int accept_one(int listener) {
    const int fd = ::accept4(listener, nullptr, nullptr, SOCK_CLOEXEC);
    const int on = 1;
    ::setsockopt(fd, IPPROTO_TCP, TCP_NODELAY, &on, sizeof on);
    return fd;
}

long long monotonic_ns() {
    timespec now{};
    clock_gettime(CLOCK_MONOTONIC, &now);
    return static_cast<long long>(now.tv_sec) * 1000000000LL + now.tv_nsec;
}

// The stamping end: every line read is stamped when read.
void stamp_lines(int fd, int out) {
    std::string pending;
    char buffer[4096];
    for (;;) {
        const ssize_t n = ::read(fd, buffer, sizeof buffer);
        if (n <= 0) return;
        const long long now = monotonic_ns();
        pending.append(buffer, static_cast<std::size_t>(n));
        for (std::size_t end; (end = pending.find('\n')) != std::string::npos; pending.erase(0, end + 1)) {
            const std::string line = pending.substr(0, end) + " " + std::to_string(now) + "\n";
            if (::write(out, line.data(), line.size()) < 0) return;
        }
    }
}

}  // namespace

int main(int argc, char** argv) {
    if (argc != 3) {
        std::fprintf(stderr, "usage: reaction_relay PORT STAMPS_FILE\n");
        return 2;
    }
    const int out = ::open(argv[2], O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC, 0644);
    if (out < 0) {
        std::perror("reaction_relay: stamps file");
        return 2;
    }
    const int inner = listen_on(0);
    sockaddr_in inner_address{};
    socklen_t length = sizeof inner_address;
    ::getsockname(inner, reinterpret_cast<sockaddr*>(&inner_address), &length);
    const pid_t stamper = ::fork();
    if (stamper == 0) {
        const int fd = accept_one(inner);
        stamp_lines(fd, out);
        _exit(0);
    }
    const int to_stamper = ::socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC, 0);
    const int on = 1;
    ::setsockopt(to_stamper, IPPROTO_TCP, TCP_NODELAY, &on, sizeof on);
    if (::connect(to_stamper, reinterpret_cast<sockaddr*>(&inner_address), sizeof inner_address) != 0) {
        std::perror("reaction_relay: connect");
        return 2;
    }
    // The first "action", as the daemon's pong(0): the client waits for it.
    const std::string first = "pong(0)\n";
    if (::write(to_stamper, first.data(), first.size()) < 0) return 1;
    const int client = accept_one(listen_on(std::atoi(argv[1])));
    std::string pending;
    char buffer[4096];
    for (;;) {
        const ssize_t n = ::read(client, buffer, sizeof buffer);
        if (n <= 0) break;
        pending.append(buffer, static_cast<std::size_t>(n));
        for (std::size_t end; (end = pending.find('\n')) != std::string::npos; pending.erase(0, end + 1)) {
            const std::string line = pending.substr(0, end);
            const std::string order = (line.rfind("ping", 0) == 0 ? "pong" + line.substr(4) : line) + "\n";
            const std::string reply = "ok " + line + "\n";
            if (::write(to_stamper, order.data(), order.size()) < 0 ||
                ::write(client, reply.data(), reply.size()) < 0)
                return 1;
        }
    }
    ::close(to_stamper);
    ::waitpid(stamper, nullptr, 0);
    return 0;
}
