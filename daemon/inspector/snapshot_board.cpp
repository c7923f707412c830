#include "inspector/snapshot_board.hpp"

namespace indigologd::inspector {

void SnapshotBoard::publish(std::shared_ptr<const Snapshot> snapshot) {
    if (!snapshot) return;
    FluentsAt entry{snapshot->history_length, snapshot->trace_seq, snapshot->fluents};
    std::shared_ptr<const Snapshot> old;  // released outside the lock
    {
        std::lock_guard<std::mutex> lock(mutex_);
        old = std::move(latest_);
        latest_ = std::move(snapshot);
        if (entry.fluents) {
            // The first snapshot at a length wins its seq (the step that made
            // it), later ones at the same length update the values only.
            auto it = by_length_.find(entry.at);
            if (it == by_length_.end()) {
                by_length_.emplace(entry.at, std::move(entry));
                while (by_length_.size() > keep_) by_length_.erase(by_length_.begin());
            } else {
                it->second.fluents = std::move(entry.fluents);
            }
        }
    }
}

std::shared_ptr<const Snapshot> SnapshotBoard::latest() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return latest_;
}

std::optional<SnapshotBoard::FluentsAt> SnapshotBoard::fluents_at(long at) const {
    std::lock_guard<std::mutex> lock(mutex_);
    auto it = by_length_.find(at);
    if (it == by_length_.end()) return std::nullopt;
    return it->second;
}

std::vector<SnapshotBoard::FluentsAt> SnapshotBoard::kept() const {
    std::vector<FluentsAt> out;
    std::lock_guard<std::mutex> lock(mutex_);
    out.reserve(by_length_.size());
    for (const auto& entry : by_length_) out.push_back({entry.second.at, entry.second.seq, nullptr});
    return out;
}

std::optional<SnapshotBoard::Clock::duration> SnapshotBoard::step_running_for() const {
    const Clock::rep started = step_started_.load(std::memory_order_relaxed);
    if (started == 0) return std::nullopt;
    return Clock::now().time_since_epoch() - Clock::duration(started);
}

void SnapshotBoard::set_ended(std::string status) {
    std::lock_guard<std::mutex> lock(mutex_);
    ended_ = std::move(status);
}

std::string SnapshotBoard::ended() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return ended_;
}

}  // namespace indigologd::inspector
