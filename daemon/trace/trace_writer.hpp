#pragma once
// The trace: one JSON object per line, with a monotonic sequence number
// (docs/trace.md). Every action executed, every sensing outcome, every
// exogenous event and the end of the run are recorded as they happen, so a
// tool can follow (`tail -f`) or replay a run.
//
// Off the hot path: a record is formatted on the caller's thread into a
// buffer, and a writer thread of the trace's own writes what has gathered
// at most flush_interval later, in one write. The first record and the
// end record are written at once (an unwritable trace shows at the start;
// the trace is complete when end() returns), and so is the buffer on
// flush(), reopen() and destruction: a run that ends, by its program or by
// a signal, leaves a complete trace.
//
// A trace that cannot be written (a full disk, /dev/full, a closed pipe on
// stdout) is a fault of the run: the first failed write or flush marks the
// writer failed, logs an error naming the trace, and calls the failure hook
// (the daemon ends the run there and exits 3); later records are dropped.
#include <atomic>
#include <chrono>
#include <cstdio>
#include <functional>
#include <mutex>
#include <optional>
#include <condition_variable>
#include <string>
#include <thread>

#include <nlohmann/json.hpp>

namespace indigologd::trace {

class TraceWriter {
public:
    // path "-" writes to stdout; an empty path keeps no trace (every call is a no-op).
    // A file is emptied first (one trace, one run) unless `append` (--trace-append).
    // Throws std::runtime_error when the file cannot be opened.
    explicit TraceWriter(const std::string& path, bool append = false);
    // How long a record may wait in the buffer before it is written.
    static constexpr std::chrono::milliseconds flush_interval{10};
    TraceWriter(const TraceWriter&) = delete;
    TraceWriter& operator=(const TraceWriter&) = delete;
    ~TraceWriter();

    // A file to write, or an observer or listener to tell (the broker, the inspector).
    bool enabled() const { return out_ != nullptr || has_observer_.load() || has_listener_.load(); }

    // Called with every record's JSON text (no newline), in order, under the
    // writer's lock: it must only queue (the broker publishes each record on
    // its own thread). Records are made for it even without a trace file.
    // Any thread; an empty function removes it.
    void set_observer(std::function<void(const std::string&)> observer);

    // The same for the inspector (--http-port), with the record's seq and
    // kind: called under the writer's lock, so in seq order; it must be short
    // and never block. An empty listener removes it.
    using Listener = std::function<void(long seq, const std::string& kind, const std::string& line)>;
    void set_listener(Listener listener);

    void action(const std::string& term, const std::string& device, long number,
                const std::optional<std::string>& outcome);
    void exog(const std::string& term, const std::string& source,
              std::chrono::system_clock::time_point arrived);
    void system(const std::string& term);
    void device(const std::string& name, const std::string& event);
    // The last record: nothing is written after it. It carries the reason
    // given to set_end_reason, if any.
    void end(const std::string& program, const std::string& status, long history_length);
    // Any other kind of record (e.g. a debug snapshot), with its own fields.
    void record(const std::string& kind, nlohmann::ordered_json fields);

    // Why the run ends, when it is not its program's own end (a signal, halt/0
    // called by the application): the `reason` of the end record. The first
    // reason given is kept.
    void set_end_reason(const std::string& reason);

    // Any thread. Called once, outside the writer's lock, on the first write
    // that fails.
    void on_failure(std::function<void()> hook);
    bool failed() const { return failed_.load(); }
    // "cannot write the trace FILE: REASON" once failed(), else empty.
    std::string failure() const;

    // Closes the trace file and opens its path again, appending (SIGHUP: after
    // logrotate moved the file, the trace goes on in a new file of that name).
    // Returns what was done, for the log. On stdout or without a trace: nothing.
    // When the path cannot be opened, the old file is kept (nothing is lost).
    std::string reopen();

    // "FILE" or "stdout".
    const std::string& name() const { return name_; }

    static std::string iso8601(std::chrono::system_clock::time_point when);

    // Writes what is buffered now (any thread); false when the trace has failed.
    bool flush();

private:
    // `fields`: the record's members after seq, time and kind, as JSON text
    // (`,"term":"up"`), or empty.
    void append(const char* kind, const std::string& fields);
    // Writes the buffer; false (the writer failed, `*hook` set to the hook
    // to call outside the lock) on the first error.
    bool write_locked(std::function<void()>* hook);
    void fail_locked(int error);
    void flusher_loop();
    std::string time_text(std::chrono::system_clock::time_point when);

    mutable std::mutex mutex_;
    std::FILE* out_ = nullptr;
    bool owns_ = false;
    bool ended_ = false;
    long seq_ = 0;
    std::string path_;
    std::string name_;
    std::string end_reason_;
    std::string failure_;
    std::atomic<bool> failed_{false};
    std::function<void()> on_failure_;
    std::function<void(const std::string&)> observer_;
    std::atomic<bool> has_observer_{false};
    Listener listener_;
    std::atomic<bool> has_listener_{false};
    std::string buffer_;      // formatted records not written yet
    std::thread flusher_;     // started with the first buffered record
    std::condition_variable flusher_wake_;
    bool stopping_ = false;
    long time_second_ = -1;   // the second time_prefix_ is for
    std::string time_prefix_; // "2026-12-21T10:58:20"
};

}  // namespace indigologd::trace
