#include "inspector/record_ring.hpp"

#include <algorithm>

namespace indigologd::inspector {

void RecordRing::append(long seq, std::string json) {
    {
        std::lock_guard<std::mutex> lock(mutex_);
        // A --trace-append file starts again at seq 1 for each run, but the
        // ring belongs to one run: a seq that does not grow starts afresh.
        if (!records_.empty() && seq <= records_.back().seq) records_.clear();
        records_.push_back({seq, std::move(json)});
        if (records_.size() > capacity_) records_.pop_front();
        if (wake_ && !wake_pending_.exchange(true)) wake_();
    }
}

void RecordRing::on_append(std::function<void()> wake) {
    std::lock_guard<std::mutex> lock(mutex_);
    wake_ = std::move(wake);
    wake_pending_ = false;
}

RecordRing::Slice RecordRing::since(long from, std::size_t limit) const {
    Slice slice;
    std::lock_guard<std::mutex> lock(mutex_);
    if (records_.empty()) return slice;
    slice.first_kept = records_.front().seq;
    slice.last = records_.back().seq;
    auto it = std::lower_bound(records_.begin(), records_.end(), from,
                               [](const Record& record, long seq) { return record.seq < seq; });
    for (; it != records_.end() && slice.records.size() < limit; ++it) slice.records.push_back(*it);
    return slice;
}

long RecordRing::last_seq() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return records_.empty() ? 0 : records_.back().seq;
}

}  // namespace indigologd::inspector
