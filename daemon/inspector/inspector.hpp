#pragma once
// The inspector as one part (docs/inspector.md): what the cycle publishes
// (SnapshotBoard), the last trace records (RecordRing), the devices heard of
// (DeviceTable), the API (ApiRouter) and the HTTP server. The daemon
// creates it for --http-port, hands every trace record to on_trace_record,
// lets the cycle publish to board(), and stops it before Prolog goes.
#include <memory>
#include <string>

#include <nlohmann/json.hpp>

#include "inspector/api_router.hpp"
#include "inspector/device_table.hpp"
#include "inspector/http_server.hpp"
#include "inspector/inspector_backend.hpp"
#include "inspector/record_ring.hpp"
#include "inspector/snapshot_board.hpp"

namespace indigologd::inspector {

struct InspectorLimits {
    std::size_t records = 10000;    // trace records kept for /api/history and the stream
    std::size_t fluent_steps = 1000;  // history lengths whose fluent values are kept
};

class Inspector {
public:
    Inspector(HttpServerConfig config, InspectorBackend& backend, InspectorLimits limits = {});
    Inspector(const Inspector&) = delete;
    Inspector& operator=(const Inspector&) = delete;
    ~Inspector();

    SnapshotBoard& board() { return board_; }
    RecordRing& ring() { return ring_; }
    DeviceTable& devices() { return devices_; }
    const ApiRouter& router() const { return router_; }

    // The trace writer's thread, in seq order: a record as the trace wrote
    // it (`line` without the newline). Short: a copy into the ring (device
    // and end records, rare, are also read for their fields).
    void on_trace_record(long seq, const std::string& kind, const std::string& line);

    void start() { server_.start(); }
    void stop() { server_.stop(); }
    unsigned short port() const { return server_.port(); }

private:
    SnapshotBoard board_;
    RecordRing ring_;
    DeviceTable devices_;
    ApiRouter router_;
    HttpServer server_;
};

}  // namespace indigologd::inspector
