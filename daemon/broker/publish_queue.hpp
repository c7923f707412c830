#pragma once
// What the daemon has to publish and the broker has not acknowledged yet.
// Every publication stays here from the moment it is accepted until its
// PUBACK (QoS 1): one that was in flight when the connection went is sent
// again on the next one, so a broker that goes away loses nothing accepted.
// The queue is bounded:
//   - actions (mqtt_action/3): beyond `max_actions` a new one is refused
//     (the action fails; nothing accepted is ever dropped);
//   - trace records: beyond `max_trace` the oldest not in flight is dropped
//     (counted), so a long outage costs memory bounded by the setting;
//   - status: one slot, the newest replaces the one not yet sent (it is
//     retained: only the last one matters).
// Not thread-safe: BrokerClient holds its lock around every call. Pure: no
// network, no clock; unit tested on its own.
#include <cstdint>
#include <deque>
#include <optional>
#include <string>

namespace indigologd::broker {

struct Publication {
    enum class Kind { action, trace, status };
    Kind kind = Kind::action;
    std::string topic;
    std::string payload;
    bool retain = false;
    std::uint64_t id = 0;  // set by the queue: 1, 2, ... in acceptance order
};

class PublishQueue {
public:
    struct Limits {
        std::size_t max_actions = 10000;
        std::size_t max_trace = 10000;
        std::size_t max_in_flight = 20;  // sent, not acknowledged, at once
    };
    PublishQueue() : PublishQueue(Limits{}) {}
    explicit PublishQueue(Limits limits) : limits_(limits) {}

    // The id given to it; nullopt when refused (actions beyond the bound).
    std::optional<std::uint64_t> push(Publication publication);

    // The next publication to send on the current connection (status
    // first, then actions and trace records in acceptance order), when
    // fewer than max_in_flight are in flight; it is then in flight.
    std::optional<Publication> next_to_send();
    // The broker's message id for a publication just sent.
    void sent(std::uint64_t id, int mid);
    // A publication that could not be sent goes back to be sent first.
    void unsend(std::uint64_t id);
    // PUBACK for `mid`: that publication is done; its id (nullopt: unknown mid).
    std::optional<std::uint64_t> acknowledged(int mid);
    // A publication that can never be sent (the library refuses it): gone.
    void discard(std::uint64_t id);
    // The connection is gone: every publication in flight is to be sent again.
    void connection_lost();

    bool done(std::uint64_t id) const;  // acknowledged (or dropped)
    bool empty() const;                 // nothing waiting, nothing in flight
    std::size_t size() const;           // waiting or in flight
    std::size_t in_flight() const { return in_flight_; }
    std::size_t actions() const { return action_count_; }
    // Trace records dropped for the bound since the last call.
    std::size_t take_dropped() {
        const std::size_t n = dropped_;
        dropped_ = 0;
        return n;
    }

private:
    struct Entry {
        Publication publication;
        bool in_flight = false;
        int mid = -1;
    };
    Entry* find(std::uint64_t id);
    const Entry* find(std::uint64_t id) const;
    void forget(std::uint64_t id);

    Limits limits_;
    std::deque<Entry> entries_;    // actions and trace records, in acceptance order
    std::optional<Entry> status_;  // the newest status not yet acknowledged
    std::uint64_t next_id_ = 0;
    std::size_t in_flight_ = 0;
    std::size_t action_count_ = 0;
    std::size_t trace_count_ = 0;
    std::size_t dropped_ = 0;
};

}  // namespace indigologd::broker
