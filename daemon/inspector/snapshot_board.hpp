#pragma once
// Where the cycle publishes a Snapshot after each step and the inspector's
// HTTP thread reads the latest. Publishing swaps a shared pointer under a
// mutex held for a few instructions (never during I/O or JSON work), so the
// cycle never waits on a reader, and a reader never sees half a snapshot.
//
// It also keeps the fluent values of the last `keep` distinct history
// lengths, for /api/fluents?at=K: after progression the projector can no
// longer evaluate an old history, so what was published is what can be shown.
#include <atomic>
#include <chrono>
#include <cstddef>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "inspector/snapshot.hpp"

namespace indigologd::inspector {

class SnapshotBoard {
public:
    using Clock = std::chrono::steady_clock;

    struct FluentsAt {
        long at = 0;   // history length
        long seq = 0;  // the last trace record written when it was published
        std::shared_ptr<const nlohmann::ordered_json> fluents;
    };

    explicit SnapshotBoard(std::size_t keep = 1000) : keep_(keep ? keep : 1) {}

    // The cycle's thread.
    void publish(std::shared_ptr<const Snapshot> snapshot);
    void step_started() { step_started_.store(Clock::now().time_since_epoch().count(), std::memory_order_relaxed); }
    void step_ended() { step_started_.store(0, std::memory_order_relaxed); }

    // Any thread. nullptr before the first publish.
    std::shared_ptr<const Snapshot> latest() const;
    // The fluents published at history length `at`; nullopt when none was
    // published there or it is no longer kept.
    std::optional<FluentsAt> fluents_at(long at) const;
    // The history lengths kept, oldest first (with their trace seq).
    std::vector<FluentsAt> kept() const;
    // How long the step being computed has been thinking; nullopt when no
    // step is being computed.
    std::optional<Clock::duration> step_running_for() const;

    std::size_t capacity() const { return keep_; }

    // The run's end status (final, failed, halted, error), from the trace's
    // end record; empty while the run goes on.
    void set_ended(std::string status);
    std::string ended() const;

private:
    const std::size_t keep_;
    mutable std::mutex mutex_;
    std::shared_ptr<const Snapshot> latest_;
    std::map<long, FluentsAt> by_length_;
    std::atomic<Clock::rep> step_started_{0};  // 0: no step
    std::string ended_;
};

}  // namespace indigologd::inspector
