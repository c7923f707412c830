#pragma once
// Settings of the inspector's HTTP server (docs/inspector.md).
#include <chrono>
#include <cstddef>
#include <string>

namespace indigologd::inspector {

struct HttpServerConfig {
    std::string address = "127.0.0.1";  // must be a loopback address: start() refuses any other
    unsigned short port = 0;            // 0: any free port (HttpServer::port())
    std::size_t max_body_bytes = 64 * 1024;   // larger: 413, connection closed
    std::size_t max_header_bytes = 16 * 1024; // larger: 431, connection closed
    std::size_t max_connections = 32;         // more: 503, connection closed
    std::size_t max_streams = 16;             // live streams among them; more: 503
    // A connection that sends no complete request for this long is closed.
    std::chrono::milliseconds idle_timeout{30000};
    // A live stream writes a comment line this often, so that a peer gone
    // silently is noticed (the write fails) and its slot freed.
    std::chrono::milliseconds heartbeat{15000};
    // Records one stream write carries at most; a slow reader falls behind
    // the ring and is told `gap`, it never makes the daemon buffer more.
    std::size_t stream_batch = 500;
};

}  // namespace indigologd::inspector
