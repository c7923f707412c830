// exog_port_ingest_per_s (the port alone, in-process; exog_ingest_daemon.sh measures
// exog_ingest_per_s through the whole daemon): exogenous events accepted per second over the port, with
// the daemon's own pieces (ExogServer, ExogPortHandler reading every line with
// Prolog and checking exog_action/1, the cycle's ExogQueue), over real TCP on
// loopback. Several connections send as fast as they can while reading their
// replies; the figure counts only when every event got "ok" and is in the
// queue, in each connection's order.
//
//   exog_ingest_bench [--events N] [--connections C]
#include "cycle/exog_port_handler.hpp"
#include "cycle/exog_queue.hpp"
#include "exog/exog_server.hpp"
#include "log/log.hpp"
#include "prolog/runtime.hpp"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <SWI-Prolog.h>

#include <chrono>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <map>
#include <string>
#include <thread>
#include <vector>

namespace {

using namespace indigologd;

class IdleControl : public cycle::CycleControl {
public:
    void pause() override {}
    void resume() override {}
    cycle::CycleStatus status() const override { return {}; }
};

int connect_loopback(unsigned short port) {
    const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
    sockaddr_in address{};
    address.sin_family = AF_INET;
    address.sin_port = htons(port);
    address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    if (fd < 0 || ::connect(fd, reinterpret_cast<sockaddr*>(&address), sizeof address) != 0) {
        std::perror("connect");
        std::exit(1);
    }
    return fd;
}

// Sends `count` events on one connection and counts the "ok" replies.
long run_connection(unsigned short port, int connection, long count) {
    const int fd = connect_loopback(port);
    std::string batch;
    for (long i = 0; i < count; ++i) {
        batch += "e(" + std::to_string(connection) + "," + std::to_string(i) + ")\n";
    }
    std::thread writer([fd, &batch] {
        std::size_t sent = 0;
        while (sent < batch.size()) {
            const ssize_t n = ::send(fd, batch.data() + sent, batch.size() - sent, MSG_NOSIGNAL);
            if (n <= 0) return;
            sent += static_cast<std::size_t>(n);
        }
        ::shutdown(fd, SHUT_WR);
    });
    long ok = 0;
    long lines = 0;
    std::string pending;
    char chunk[65536];
    while (lines < count) {
        const ssize_t n = ::recv(fd, chunk, sizeof chunk, 0);
        if (n <= 0) break;
        pending.append(chunk, static_cast<std::size_t>(n));
        std::size_t start = 0;
        for (std::size_t nl; (nl = pending.find('\n', start)) != std::string::npos; start = nl + 1) {
            ++lines;
            if (pending.compare(start, 3, "ok ") == 0) ++ok;
        }
        pending.erase(0, start);
    }
    writer.join();
    ::close(fd);
    return ok;
}

}  // namespace

int main(int argc, char** argv) {
    long events = 100000;
    int connections = 4;
    for (int i = 1; i + 1 < argc; i += 2) {
        if (std::strcmp(argv[i], "--events") == 0) events = std::atol(argv[i + 1]);
        if (std::strcmp(argv[i], "--connections") == 0) connections = std::atoi(argv[i + 1]);
    }
    log::set_level(log::Level::warn);
    prolog::Runtime::initialize(argv[0]);
    const std::string domain = std::string(TEST_BINARY_DIR) + "/exog_ingest_bench_domain.pl";
    std::ofstream(domain) << "exog_action(e(C, I)) :- integer(C), integer(I).\n";
    prolog::Runtime::load_user_files({domain});

    cycle::ExogQueue queue;
    IdleControl control;
    cycle::ExogPortHandler handler(queue, control, prolog::Runtime::prolog_dir());
    exog::ExogServerConfig config;
    config.lines_per_second = 0;  // the bench measures the port, not its rate limit
    exog::ExogServer server(config, handler);
    server.start();

    // Warm up: the first line loads exog_port.pl and attaches the engine.
    run_connection(server.port(), -1, 100);
    queue.take_all();

    const long per_connection = events / connections;
    const long total = per_connection * connections;
    std::vector<long> accepted(static_cast<std::size_t>(connections), 0);
    const auto start = std::chrono::steady_clock::now();
    std::vector<std::thread> clients;
    for (int c = 0; c < connections; ++c) {
        clients.emplace_back([&, c] { accepted[c] = run_connection(server.port(), c, per_connection); });
    }
    for (auto& t : clients) t.join();
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    server.stop();

    long ok = 0;
    for (long a : accepted) ok += a;
    const auto queued = queue.take_all();
    // None lost: every event is queued once, in its connection's order.
    std::map<int, long> next;
    bool ordered = true;
    for (const auto& event : queued) {
        int c = 0;
        long i = 0;
        if (std::sscanf(event.text.c_str(), "e(%d,%ld)", &c, &i) != 2 || next[c]++ != i) ordered = false;
    }
    const bool complete = ok == total && static_cast<long>(queued.size()) == total && ordered;
    std::printf("events %ld connections %d seconds %.3f accepted %ld queued %zu in_order %s\n", total,
                connections, seconds, ok, queued.size(), ordered ? "yes" : "no");
    std::printf("exog_port_ingest_per_s %.0f\n", complete ? total / seconds : 0.0);
    std::fflush(stdout);
    PL_cleanup(0);
    return complete ? 0 : 1;
}
