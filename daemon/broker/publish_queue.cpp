#include "broker/publish_queue.hpp"

#include <algorithm>

namespace indigologd::broker {

std::optional<std::uint64_t> PublishQueue::push(Publication publication) {
    using Kind = Publication::Kind;
    if (publication.kind == Kind::action && action_count_ >= limits_.max_actions) return std::nullopt;
    publication.id = ++next_id_;
    const std::uint64_t id = publication.id;
    if (publication.kind == Kind::status) {
        // A status in flight stays in flight (its PUBACK must find it); the
        // new one waits in the slot behind it only if the old one is not
        // in flight, else it replaces it once acknowledged: keep it simple,
        // the newest wins and is sent next.
        if (status_ && status_->in_flight) --in_flight_;
        status_ = Entry{std::move(publication), false, -1};
        return id;
    }
    if (publication.kind == Kind::trace) {
        if (trace_count_ >= limits_.max_trace) {
            const auto oldest = std::find_if(entries_.begin(), entries_.end(), [](const Entry& e) {
                return e.publication.kind == Kind::trace && !e.in_flight;
            });
            if (oldest == entries_.end()) return std::nullopt;  // all in flight: drop the new one
            entries_.erase(oldest);
            --trace_count_;
            ++dropped_;
        }
        ++trace_count_;
    } else {
        ++action_count_;
    }
    entries_.push_back(Entry{std::move(publication), false, -1});
    return id;
}

std::optional<Publication> PublishQueue::next_to_send() {
    if (in_flight_ >= limits_.max_in_flight) return std::nullopt;
    Entry* entry = nullptr;
    if (status_ && !status_->in_flight) {
        entry = &*status_;
    } else {
        const auto it = std::find_if(entries_.begin(), entries_.end(), [](const Entry& e) { return !e.in_flight; });
        if (it != entries_.end()) entry = &*it;
    }
    if (!entry) return std::nullopt;
    entry->in_flight = true;
    entry->mid = -1;
    ++in_flight_;
    return entry->publication;
}

PublishQueue::Entry* PublishQueue::find(std::uint64_t id) {
    if (status_ && status_->publication.id == id) return &*status_;
    const auto it = std::find_if(entries_.begin(), entries_.end(),
                                 [id](const Entry& e) { return e.publication.id == id; });
    return it == entries_.end() ? nullptr : &*it;
}

const PublishQueue::Entry* PublishQueue::find(std::uint64_t id) const {
    return const_cast<PublishQueue*>(this)->find(id);
}

void PublishQueue::sent(std::uint64_t id, int mid) {
    if (Entry* entry = find(id)) entry->mid = mid;
}

void PublishQueue::unsend(std::uint64_t id) {
    Entry* entry = find(id);
    if (!entry || !entry->in_flight) return;
    entry->in_flight = false;
    entry->mid = -1;
    --in_flight_;
}

void PublishQueue::discard(std::uint64_t id) {
    unsend(id);
    forget(id);
}

void PublishQueue::forget(std::uint64_t id) {
    if (status_ && status_->publication.id == id) {
        status_.reset();
        return;
    }
    const auto it = std::find_if(entries_.begin(), entries_.end(),
                                 [id](const Entry& e) { return e.publication.id == id; });
    if (it == entries_.end()) return;
    if (it->publication.kind == Publication::Kind::action) --action_count_;
    else --trace_count_;
    entries_.erase(it);
}

std::optional<std::uint64_t> PublishQueue::acknowledged(int mid) {
    Entry* entry = nullptr;
    if (status_ && status_->in_flight && status_->mid == mid) {
        entry = &*status_;
    } else {
        const auto it = std::find_if(entries_.begin(), entries_.end(),
                                     [mid](const Entry& e) { return e.in_flight && e.mid == mid; });
        if (it != entries_.end()) entry = &*it;
    }
    if (!entry) return std::nullopt;
    const std::uint64_t id = entry->publication.id;
    --in_flight_;
    forget(id);
    return id;
}

void PublishQueue::connection_lost() {
    if (status_) {
        status_->in_flight = false;
        status_->mid = -1;
    }
    for (Entry& entry : entries_) {
        entry.in_flight = false;
        entry.mid = -1;
    }
    in_flight_ = 0;
}

bool PublishQueue::done(std::uint64_t id) const { return id != 0 && id <= next_id_ && !find(id); }

bool PublishQueue::empty() const { return entries_.empty() && !status_; }

std::size_t PublishQueue::size() const { return entries_.size() + (status_ ? 1 : 0); }

}  // namespace indigologd::broker
