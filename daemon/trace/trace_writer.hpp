#pragma once
// The trace: one JSON object per line, append-only, flushed per event, with
// a monotonic sequence number (PROTOCOL.md §3). Every action executed, every
// sensing outcome, every exogenous event and the end of the run are written
// as they happen, so a tool can follow (`tail -f`) or replay a run.
#include <chrono>
#include <cstdio>
#include <mutex>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

namespace indigologd::trace {

class TraceWriter {
public:
    // path "-" writes to stdout; an empty path keeps no trace (every call is a no-op).
    explicit TraceWriter(const std::string& path);
    TraceWriter(const TraceWriter&) = delete;
    TraceWriter& operator=(const TraceWriter&) = delete;
    ~TraceWriter();

    bool enabled() const { return out_ != nullptr; }

    void action(const std::string& term, const std::string& device, long number,
                const std::optional<std::string>& outcome);
    void exog(const std::string& term, const std::string& source,
              std::chrono::system_clock::time_point arrived);
    void system(const std::string& term);
    void device(const std::string& name, const std::string& event);
    void end(const std::string& program, const std::string& status, long history_length);
    // Any other kind of record (e.g. a debug snapshot), with its own fields.
    void record(const std::string& kind, nlohmann::ordered_json fields);

    static std::string iso8601(std::chrono::system_clock::time_point when);

private:
    std::mutex mutex_;
    std::FILE* out_ = nullptr;
    bool owns_ = false;
    long seq_ = 0;
};

}  // namespace indigologd::trace
