#pragma once
// What the inspector answers to one HTTP request (docs/inspector.md): the
// page, /api/state, /api/history, /api/fluents, /api/exog, /api/control,
// and whether /api/stream may start. Pure apart from what it reads and the
// backend it calls, so it is tested without sockets; the session does the
// I/O, the body and header limits and the stream itself.
#include <cstddef>
#include <string>
#include <utility>
#include <vector>

#include "inspector/device_table.hpp"
#include "inspector/inspector_backend.hpp"
#include "inspector/record_ring.hpp"
#include "inspector/snapshot_board.hpp"

namespace indigologd::inspector {

struct HttpRequest {
    std::string method;  // GET, POST, ...
    std::string target;  // path and query: /api/history?from=3
    std::string host;    // the Host header
    std::string origin;  // the Origin header, empty when absent
    std::string body;
};

struct HttpResponse {
    int status = 200;
    std::string content_type = "application/json";
    std::string body;
    std::string allow;        // for 405: the methods the path takes
    bool stream = false;      // 200 for /api/stream: the session starts the event stream
    long stream_from = 0;     // its first seq
};

class ApiRouter {
public:
    ApiRouter(SnapshotBoard& board, RecordRing& ring, DeviceTable& devices, InspectorBackend& backend)
        : board_(board), ring_(ring), devices_(devices), backend_(backend) {}

    HttpResponse handle(const HttpRequest& request) const;

    // /api/state's JSON (also the stream's first event).
    std::string state_json() const;

    static constexpr std::size_t kHistoryLimit = 10000;  // records per /api/history answer

private:
    HttpResponse history(const std::string& query) const;
    HttpResponse fluents(const std::string& query) const;
    HttpResponse exog(const HttpRequest& request) const;
    HttpResponse control(const HttpRequest& request) const;
    HttpResponse stream(const std::string& query) const;

    SnapshotBoard& board_;
    RecordRing& ring_;
    DeviceTable& devices_;
    InspectorBackend& backend_;
};

// Helpers shared with the session and the tests.
HttpResponse error_response(int status, const std::string& message);
// Host names a loopback address (127.x.y.z, localhost, [::1]), any port:
// a page of another site that got its name to resolve to 127.0.0.1 (DNS
// rebinding) sends its own name and is refused.
bool loopback_host(const std::string& host);
// An integer query parameter; false when absent, `bad` when present but not
// a non-negative integer.
bool query_long(const std::string& query, const std::string& name, long& value, bool& bad);

}  // namespace indigologd::inspector
