#pragma once
// Settings of the exogenous-event port (docs/exog-port.md). The defaults let a
// script push tens of thousands of events quickly while one misbehaving peer
// cannot take more than bounded memory and its own connection.
#include <chrono>
#include <cstddef>
#include <string>

namespace indigologd::exog {

struct ExogServerConfig {
    std::string address = "127.0.0.1";  // loopback only unless told otherwise
    unsigned short port = 0;            // 0: any free port (see ExogServer::port())
    std::size_t max_line_bytes = 64 * 1024;  // longer: error reply, connection closed
    std::size_t max_connections = 64;        // more: error reply, connection closed
    // Per connection: a script may send line_burst lines at once (10 000
    // events in one go fit), then lines_per_second on average; a peer that
    // floods faster is cut off before it starves the others.
    double lines_per_second = 20000;  // <= 0: no limit
    double line_burst = 20000;
    // Replies queued for a peer that does not read them; beyond this the
    // connection stops reading until the peer catches up.
    std::size_t max_pending_reply_bytes = 1024 * 1024;
    // After the last reply of a connection closed for a limit, how long its
    // remaining input is read and dropped, so that the reply is not lost to
    // a TCP reset.
    std::chrono::milliseconds linger{2000};
    // A connection that completes no line for this long is told `error idle
    // timeout` and closed, so that silent clients cannot hold every slot.
    // Zero: never.
    std::chrono::milliseconds idle_timeout{300000};
};

}  // namespace indigologd::exog
