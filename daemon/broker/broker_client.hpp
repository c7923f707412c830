#pragma once
// The daemon's connection to its MQTT broker (docs/mqtt.md). One thread of
// its own drives libmosquitto (MQTT 5, QoS 1) with poll(): it connects,
// subscribes to the application's topic filters, hands every message on
// them to the MessageHandler it is given, and publishes what the daemon
// queues (actions, trace records, the retained status). When the broker
// goes away it logs it and reconnects with backoff; publications wait in a
// bounded PublishQueue until the broker acknowledges them, and are sent
// again after a reconnect, so nothing accepted is lost while it is down.
// The broker keeps the session (our subscriptions, messages for us) across
// an outage; the first connection of a run starts a fresh one.
//
// A fresh libmosquitto client is made for every connection, so that what
// is resent after a reconnect is decided here, once, and never also by the
// library. Nothing here blocks the cycle: publish() only queues.
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>

#include "broker/broker_config.hpp"
#include "broker/publish_queue.hpp"
#include "wire/accept_backoff.hpp"

struct mosquitto;
struct mosquitto_message;

namespace indigologd::broker {

// What the daemon is doing, for the retained status topic.
struct StatusReport {
    std::string state = "running";  // running, waiting, paused, ended
    long history_length = 0;
    std::string last_action;        // term text; empty: none yet
    std::size_t pending_events = 0;
    std::string end_status;         // final, failed, halted, error once ended
};

// The JSON payload of the status topic.
std::string status_payload(const std::string& agent, const StatusReport& report);

class BrokerClient {
public:
    // Called on the broker's thread for every message on a subscribed
    // topic (and not longer than config.max_payload): must not block for
    // long. `received`: when it was read.
    using MessageHandler = std::function<void(const std::string& topic, const std::string& payload,
                                              std::chrono::steady_clock::time_point received)>;
    using StatusSource = std::function<StatusReport()>;

    enum class Delivery {
        acknowledged,  // the broker has it (PUBACK)
        queued,        // the broker is away or slow: it waits in the queue, sent on reconnect
        refused,       // the queue is full (or the client is stopping): not accepted
    };

    BrokerClient(BrokerConfig config, MessageHandler on_message);
    ~BrokerClient();
    BrokerClient(const BrokerClient&) = delete;
    BrokerClient& operator=(const BrokerClient&) = delete;

    // Polled on the broker's thread every config.status_poll; a changed
    // report is published (retained). Set before start().
    void set_status_source(StatusSource source);

    // Runs first on the broker's thread (the daemon gives it its Prolog
    // engine there, so that the first message costs no more than the
    // next). Set before start().
    void set_thread_start(std::function<void()> hook) { thread_start_ = std::move(hook); }

    // Starts the thread; the first connection is made there (a broker that
    // is not up yet is retried like one that went away).
    void start();

    // Any thread. Queues a publication (QoS 1); false when refused.
    bool publish(Publication publication);
    // Any thread. Queues an action's publication and waits for its PUBACK
    // for at most config.ack_wait, or less when the broker is away.
    Delivery publish_and_wait(const std::string& topic, const std::string& payload);
    // A trace record (JSON text) for indigologd/NAME/trace.
    void publish_trace(const std::string& line);
    // The last status (state `ended`): no more polling after it.
    void publish_final_status(const StatusReport& report);

    // Waits that are under way return now (as queued); any thread.
    void cancel_waits();

    // Tries for at most `grace` to have every queued publication
    // acknowledged, then disconnects cleanly (the broker then keeps our
    // retained status, not the will) and joins the thread. Logs what is
    // left unacknowledged. Idempotent.
    void stop(std::chrono::milliseconds grace = std::chrono::milliseconds(5000));

    bool connected() const { return connected_.load(); }
    // Waits until connected (tests, startup logs); false on timeout.
    bool wait_connected(std::chrono::milliseconds timeout);
    // Publications accepted and not yet acknowledged.
    std::size_t unacknowledged() const;
    // Connections made so far (1 after the first).
    long connections() const { return connections_.load(); }

    const BrokerConfig& config() const { return config_; }

private:
    enum class Phase { down, connecting, up };

    void run();
    void begin_connect();
    void drop(const std::string& reason);
    void send_pending();
    void poll_status(bool force);
    void wake();
    void finish();

    // libmosquitto's callbacks (broker thread, inside loop_read).
    friend struct Callbacks;
    void handle_connect(int rc);
    void handle_disconnect(int rc);
    void handle_publish(int mid, int reason);
    void handle_message(const struct mosquitto_message* message);

    BrokerConfig config_;
    MessageHandler on_message_;
    StatusSource status_source_;
    std::function<void()> thread_start_;

    // Broker thread only.
    wire::AcceptBackoff backoff_;  // between connection attempts
    struct mosquitto* mosq_ = nullptr;
    Phase phase_ = Phase::down;
    bool session_started_ = false;  // a session exists at the broker: resume it
    bool resume_session_ = false;   // the first connection is done: resume its session
    std::chrono::steady_clock::time_point phase_since_{};
    std::chrono::steady_clock::time_point next_attempt_{};
    std::chrono::steady_clock::time_point next_status_poll_{};
    std::string last_status_;
    std::string last_failure_;  // why the last connection attempt failed
    bool ever_up_ = false;
    bool logged_down_ = false;

    std::thread thread_;
    int wake_fd_ = -1;  // eventfd: a publication queued, stop asked

    mutable std::mutex mutex_;
    std::condition_variable changed_;  // an ack, a connection change, a cancel
    PublishQueue queue_;
    bool stopping_ = false;
    bool final_status_ = false;
    bool stopped_ = false;
    long cancel_generation_ = 0;
    std::chrono::steady_clock::time_point flush_deadline_{};
    std::atomic<bool> connected_{false};
    std::atomic<long> connections_{0};
    std::size_t trace_dropped_total_ = 0;
};

}  // namespace indigologd::broker
