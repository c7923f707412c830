#pragma once
// The last `capacity` trace records, as the trace writer wrote them (one
// JSON object each, without the newline), for /api/history and the live
// stream. The trace writer appends under its own lock, in seq order; readers
// copy what they need under a short lock of the ring's own. When a record
// arrives the ring calls its wake-up hook, at most once until someone reads
// (take_wakeup), so a burst of records costs the HTTP side one wake-up.
#include <atomic>
#include <cstddef>
#include <deque>
#include <functional>
#include <mutex>
#include <string>
#include <vector>

namespace indigologd::inspector {

class RecordRing {
public:
    struct Record {
        long seq = 0;
        std::string json;
    };
    struct Slice {
        std::vector<Record> records;  // seq >= from, oldest first, at most `limit`
        long first_kept = 0;          // the oldest seq still kept (0: none yet)
        long last = 0;                // the newest seq (0: none yet)
    };

    explicit RecordRing(std::size_t capacity = 10000) : capacity_(capacity ? capacity : 1) {}

    // The trace writer's thread (any thread, one at a time in seq order).
    void append(long seq, std::string json);

    // Any thread.
    Slice since(long from, std::size_t limit) const;
    long last_seq() const;

    // Called (from append's thread) when records arrive and no wake-up is
    // pending; it must not block (the HTTP server posts to its io_context).
    // Set and cleared under the ring's lock: once cleared, it is never called again.
    void on_append(std::function<void()> wake);
    // The reader's side: the next append calls the hook again.
    void rearm() { wake_pending_.store(false); }

    std::size_t capacity() const { return capacity_; }

private:
    const std::size_t capacity_;
    mutable std::mutex mutex_;
    std::deque<Record> records_;
    std::function<void()> wake_;
    std::atomic<bool> wake_pending_{false};
};

}  // namespace indigologd::inspector
