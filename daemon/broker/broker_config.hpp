#pragma once
// How the daemon talks to its MQTT broker (--mqtt HOST:PORT, --agent-name).
#include <chrono>
#include <string>
#include <vector>

#include "broker/publish_queue.hpp"

namespace indigologd::broker {

struct BrokerConfig {
    std::string host = "127.0.0.1";
    unsigned short port = 1883;
    std::string agent;      // NAME: topics indigologd/NAME/..., client id indigologd-NAME
    std::vector<std::string> subscriptions;  // topic filters (mqtt_subscribe/1), checked
    int keepalive_seconds = 30;
    // Reconnecting: the first retry after `backoff_first`, doubling to `backoff_most`.
    std::chrono::milliseconds backoff_first{100};
    std::chrono::milliseconds backoff_most{5000};
    // A connection whose CONNACK does not come in this long is dropped and retried.
    std::chrono::milliseconds connack_timeout{5000};
    // How long an action waits for its PUBACK before it counts as queued
    // (it stays in the queue, is sent again after a reconnect).
    std::chrono::milliseconds ack_wait{2000};
    // The broker keeps our session (subscriptions, messages for us) this
    // long after the connection goes, so an outage loses no message sent to
    // us. The first connection of a run starts a fresh session.
    unsigned session_expiry_seconds = 3600;
    // How often the status source is asked whether the status changed.
    std::chrono::milliseconds status_poll{200};
    std::size_t max_payload = 64 * 1024;  // longer messages are refused (as port lines)
    PublishQueue::Limits limits;

    std::string client_id() const { return "indigologd-" + agent; }
    std::string status_topic() const { return "indigologd/" + agent + "/status"; }
    std::string trace_topic() const { return "indigologd/" + agent + "/trace"; }
    std::string address() const { return host + ":" + std::to_string(port); }
};

// "HOST:PORT" or "HOST" (port 1883; "[::1]:PORT" for IPv6); false with
// `why` for anything else.
bool parse_broker_address(const std::string& text, BrokerConfig& config, std::string& why);

// Empty when `name` can be an agent's name (a topic level: no `/`, `+`,
// `#`, not empty, printable); otherwise why not.
std::string agent_name_problem(const std::string& name);

}  // namespace indigologd::broker
