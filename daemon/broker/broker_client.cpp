#include "broker/broker_client.hpp"

#include <mosquitto.h>
#include <mqtt_protocol.h>
#include <poll.h>
#include <sys/eventfd.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <mutex>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "broker/topic_filter.hpp"
#include "log/log.hpp"

namespace indigologd::broker {

namespace {

constexpr std::string_view kLog = "mqtt";
constexpr int kQos = 1;

void init_library() {
    static std::once_flag once;
    std::call_once(once, [] { mosquitto_lib_init(); });
}

std::string error_text(int rc) {
    if (rc == MOSQ_ERR_ERRNO) return std::strerror(errno);
    return mosquitto_strerror(rc);
}

}  // namespace

std::string status_payload(const std::string& agent, const StatusReport& report) {
    nlohmann::ordered_json json = {{"agent", agent},
                                   {"state", report.state},
                                   {"history_length", report.history_length},
                                   {"last_action", report.last_action},
                                   {"pending_events", report.pending_events}};
    if (!report.end_status.empty()) json["status"] = report.end_status;
    return json.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
}

// libmosquitto calls plain functions; `self` is the client.
struct Callbacks {
    static void connect(struct mosquitto*, void* self, int rc, int, const mosquitto_property*) {
        static_cast<BrokerClient*>(self)->handle_connect(rc);
    }
    static void disconnect(struct mosquitto*, void* self, int rc, const mosquitto_property*) {
        static_cast<BrokerClient*>(self)->handle_disconnect(rc);
    }
    static void publish(struct mosquitto*, void* self, int mid, int reason, const mosquitto_property*) {
        static_cast<BrokerClient*>(self)->handle_publish(mid, reason);
    }
    static void message(struct mosquitto*, void* self, const struct mosquitto_message* message,
                        const mosquitto_property*) {
        static_cast<BrokerClient*>(self)->handle_message(message);
    }
};

BrokerClient::BrokerClient(BrokerConfig config, MessageHandler on_message)
    : config_(std::move(config)), on_message_(std::move(on_message)),
      backoff_(config_.backoff_first, config_.backoff_most, std::chrono::milliseconds(30000)),
      queue_(config_.limits) {
    init_library();
    wake_fd_ = ::eventfd(0, EFD_NONBLOCK | EFD_CLOEXEC);
    if (wake_fd_ < 0) throw std::runtime_error(std::string("mqtt: no eventfd: ") + std::strerror(errno));
}

BrokerClient::~BrokerClient() {
    stop(std::chrono::milliseconds(0));
    if (wake_fd_ >= 0) ::close(wake_fd_);
}

void BrokerClient::set_status_source(StatusSource source) { status_source_ = std::move(source); }

void BrokerClient::start() {
    if (thread_.joinable()) return;
    log::info(kLog) << "agent " << config_.agent << ": connecting to the MQTT broker " << config_.address();
    thread_ = std::thread([this] { run(); });
}

void BrokerClient::wake() {
    const std::uint64_t one = 1;
    // A full counter (never in practice) still wakes the thread.
    [[maybe_unused]] ssize_t n = ::write(wake_fd_, &one, sizeof one);
}

bool BrokerClient::publish(Publication publication) {
    {
        std::lock_guard<std::mutex> lock(mutex_);
        if (stopped_) return false;
        if (!queue_.push(std::move(publication))) return false;
    }
    wake();
    return true;
}

BrokerClient::Delivery BrokerClient::publish_and_wait(const std::string& topic, const std::string& payload) {
    Publication publication;
    publication.kind = Publication::Kind::action;
    publication.topic = topic;
    publication.payload = payload;
    std::unique_lock<std::mutex> lock(mutex_);
    if (stopped_) return Delivery::refused;
    const std::optional<std::uint64_t> id = queue_.push(std::move(publication));
    if (!id) return Delivery::refused;
    lock.unlock();
    wake();
    lock.lock();
    const long generation = cancel_generation_;
    const bool acked = changed_.wait_for(lock, config_.ack_wait, [&] {
        return queue_.done(*id) || !connected_.load() || cancel_generation_ != generation || stopped_;
    }) && queue_.done(*id);
    return acked ? Delivery::acknowledged : Delivery::queued;
}

void BrokerClient::publish_trace(const std::string& line) {
    Publication publication;
    publication.kind = Publication::Kind::trace;
    publication.topic = config_.trace_topic();
    publication.payload = line;
    publish(std::move(publication));
}

void BrokerClient::publish_final_status(const StatusReport& report) {
    Publication publication;
    publication.kind = Publication::Kind::status;
    publication.topic = config_.status_topic();
    publication.payload = status_payload(config_.agent, report);
    publication.retain = true;
    {
        std::lock_guard<std::mutex> lock(mutex_);
        final_status_ = true;
        if (stopped_) return;
        queue_.push(std::move(publication));
    }
    wake();
}

void BrokerClient::cancel_waits() {
    {
        std::lock_guard<std::mutex> lock(mutex_);
        ++cancel_generation_;
    }
    changed_.notify_all();
}

bool BrokerClient::wait_connected(std::chrono::milliseconds timeout) {
    std::unique_lock<std::mutex> lock(mutex_);
    return changed_.wait_for(lock, timeout, [this] { return connected_.load(); });
}

std::size_t BrokerClient::unacknowledged() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return queue_.size();
}

void BrokerClient::stop(std::chrono::milliseconds grace) {
    {
        std::lock_guard<std::mutex> lock(mutex_);
        if (!stopping_) {
            stopping_ = true;
            flush_deadline_ = std::chrono::steady_clock::now() + grace;
        } else {
            flush_deadline_ = std::min(flush_deadline_, std::chrono::steady_clock::now() + grace);
        }
    }
    wake();
    changed_.notify_all();
    if (thread_.joinable()) thread_.join();
    std::lock_guard<std::mutex> lock(mutex_);
    stopped_ = true;
}

void BrokerClient::run() {
    using Clock = std::chrono::steady_clock;
    if (thread_start_) {
        try {
            thread_start_();
        } catch (const std::exception& error) {
            log::error(kLog) << "the broker's thread could not be prepared: " << error.what();
        }
    }
    wire::AcceptBackoff& backoff = backoff_;
    next_attempt_ = Clock::now();
    next_status_poll_ = Clock::now();
    for (;;) {
        const Clock::time_point now = Clock::now();
        {
            std::lock_guard<std::mutex> lock(mutex_);
            if (stopping_ && (queue_.empty() || now >= flush_deadline_)) break;
        }
        if (phase_ == Phase::down) {
            if (now >= next_attempt_) {
                begin_connect();
                if (phase_ == Phase::down) {
                    const wire::AcceptBackoff::Retry retry = backoff.failed(now);
                    next_attempt_ = Clock::now() + retry.delay;
                    if (retry.log || !logged_down_) {
                        log::warn(kLog) << "broker " << config_.address() << " unreachable ("
                                        << last_failure_ << "); retrying in "
                                        << retry.delay.count() << " ms"
                                        << (retry.unlogged ? " (" + std::to_string(retry.unlogged) +
                                                                 " failed attempts not logged)"
                                                           : std::string());
                        logged_down_ = true;
                    }
                }
                continue;
            }
        } else if (phase_ == Phase::connecting && now - phase_since_ > config_.connack_timeout) {
            drop("no answer (CONNACK) within " + std::to_string(config_.connack_timeout.count()) + " ms");
            continue;
        }
        if (phase_ == Phase::up) {
            if (backoff.failures()) backoff.succeeded();
            send_pending();
            poll_status(false);
        }
        // Wait for the socket, a wake-up, or the next thing to do in time.
        pollfd fds[2] = {{wake_fd_, POLLIN, 0}, {-1, 0, 0}};
        nfds_t count = 1;
        int timeout_ms = 100;  // keepalive (loop_misc), status polls, deadlines
        if (phase_ == Phase::down) {
            const auto until = std::chrono::duration_cast<std::chrono::milliseconds>(next_attempt_ - now).count();
            timeout_ms = static_cast<int>(std::clamp<long long>(until, 0, 100));
        } else if (const int sock = mosquitto_socket(mosq_); sock >= 0) {
            fds[1].fd = sock;
            fds[1].events = POLLIN | (mosquitto_want_write(mosq_) ? POLLOUT : 0);
            count = 2;
        }
        if (::poll(fds, count, timeout_ms) < 0 && errno != EINTR) {
            log::error(kLog) << "poll: " << std::strerror(errno);
        }
        if (fds[0].revents & POLLIN) {
            std::uint64_t value;
            [[maybe_unused]] ssize_t n = ::read(wake_fd_, &value, sizeof value);
        }
        if (count == 2 && phase_ != Phase::down) {
            int rc = MOSQ_ERR_SUCCESS;
            if (fds[1].revents & (POLLIN | POLLHUP | POLLERR)) rc = mosquitto_loop_read(mosq_, 1);
            if (rc == MOSQ_ERR_SUCCESS && phase_ != Phase::down && (fds[1].revents & POLLOUT))
                rc = mosquitto_loop_write(mosq_, 1);
            if (rc == MOSQ_ERR_SUCCESS && phase_ != Phase::down) rc = mosquitto_loop_misc(mosq_);
            if (resume_session_) {
                resume_session_ = false;
                phase_ = Phase::down;  // quietly: this is no loss of the broker
                mosquitto_disconnect(mosq_);
                mosquitto_loop_write(mosq_, 1);
                next_attempt_ = Clock::now();
                continue;
            }
            if (rc != MOSQ_ERR_SUCCESS && phase_ != Phase::down) {
                drop(rc == MOSQ_ERR_CONN_LOST || rc == MOSQ_ERR_NO_CONN ? std::string("connection lost")
                                                                        : error_text(rc));
            }
        }
    }
    finish();
}

void BrokerClient::begin_connect() {
    // A fresh client for each connection: the library keeps no message of
    // the last one to send again; the queue decides what is resent.
    const bool clean_start = !session_started_;
    if (mosq_) {
        mosquitto_reinitialise(mosq_, config_.client_id().c_str(), clean_start, this);
    } else {
        mosq_ = mosquitto_new(config_.client_id().c_str(), clean_start, this);
        if (!mosq_) {
            log::error(kLog) << "cannot make an MQTT client: " << std::strerror(errno);
            return;
        }
    }
    mosquitto_int_option(mosq_, MOSQ_OPT_PROTOCOL_VERSION, MQTT_PROTOCOL_V5);
    mosquitto_int_option(mosq_, MOSQ_OPT_TCP_NODELAY, 1);
    mosquitto_max_inflight_messages_set(mosq_, 0);  // the queue limits what is in flight
    mosquitto_connect_v5_callback_set(mosq_, Callbacks::connect);
    mosquitto_disconnect_v5_callback_set(mosq_, Callbacks::disconnect);
    mosquitto_publish_v5_callback_set(mosq_, Callbacks::publish);
    mosquitto_message_v5_callback_set(mosq_, Callbacks::message);
    // A daemon that vanishes without saying goodbye shows as `lost`.
    StatusReport lost;
    lost.state = "lost";
    const std::string will = status_payload(config_.agent, lost);
    mosquitto_will_set_v5(mosq_, config_.status_topic().c_str(), static_cast<int>(will.size()), will.data(), kQos,
                          true, nullptr);
    mosquitto_property* properties = nullptr;
    mosquitto_property_add_int32(&properties, MQTT_PROP_SESSION_EXPIRY_INTERVAL, config_.session_expiry_seconds);
    const int rc = mosquitto_connect_bind_v5(mosq_, config_.host.c_str(), config_.port, config_.keepalive_seconds,
                                             nullptr, properties);
    mosquitto_property_free_all(&properties);
    if (rc != MOSQ_ERR_SUCCESS) {
        last_failure_ = error_text(rc);
        log::debug(kLog) << "connecting to " << config_.address() << ": " << last_failure_;
        return;  // still down: the caller backs off
    }
    phase_ = Phase::connecting;
    phase_since_ = std::chrono::steady_clock::now();
}

void BrokerClient::handle_connect(int rc) {
    if (rc != 0) {
        drop(std::string("the broker refused the connection: ") + mosquitto_reason_string(rc));
        return;
    }
    if (!session_started_) {
        // A fresh session (clean start) now exists at the broker. mosquitto
        // keeps across its own restart only a session that was resumed, so
        // resume it at once (the loop disconnects and connects again).
        session_started_ = true;
        resume_session_ = true;
        return;
    }
    phase_ = Phase::up;
    phase_since_ = std::chrono::steady_clock::now();
    ++connections_;
    if (ever_up_) log::warn(kLog) << "reconnected to the broker " << config_.address();
    else log::info(kLog) << "connected to the broker " << config_.address() << " as " << config_.client_id();
    ever_up_ = true;
    logged_down_ = false;
    for (const std::string& filter : config_.subscriptions) {
        const int sub = mosquitto_subscribe_v5(mosq_, nullptr, filter.c_str(), kQos, 0, nullptr);
        if (sub != MOSQ_ERR_SUCCESS) log::error(kLog) << "cannot subscribe to " << filter << ": " << error_text(sub);
        else log::debug(kLog) << "subscribed to " << filter;
    }
    last_status_.clear();  // publish the status again on every connection
    {
        std::lock_guard<std::mutex> lock(mutex_);
        connected_ = true;
    }
    changed_.notify_all();
}

void BrokerClient::handle_disconnect(int rc) {
    if (phase_ == Phase::down) return;
    drop(rc == 0 ? std::string("disconnected") : std::string("disconnected: ") + error_text(rc));
}

void BrokerClient::drop(const std::string& reason) {
    const bool was_up = phase_ == Phase::up;
    phase_ = Phase::down;
    next_attempt_ = std::chrono::steady_clock::now() + backoff_.failed().delay;
    if (mosq_) mosquitto_disconnect(mosq_);  // closes the socket (no-op if gone)
    std::size_t waiting;
    {
        std::lock_guard<std::mutex> lock(mutex_);
        queue_.connection_lost();
        waiting = queue_.size();
        connected_ = false;
    }
    changed_.notify_all();
    if (was_up) {
        log::warn(kLog) << "lost the broker " << config_.address() << " (" << reason << "); " << waiting
                        << " publication(s) wait for it; reconnecting";
        logged_down_ = true;
    } else {
        log::debug(kLog) << "connection to " << config_.address() << " failed: " << reason;
    }
}

void BrokerClient::send_pending() {
    for (;;) {
        std::optional<Publication> next;
        {
            std::lock_guard<std::mutex> lock(mutex_);
            next = queue_.next_to_send();
            if (const std::size_t dropped = queue_.take_dropped()) {
                if (trace_dropped_total_ == 0)
                    log::warn(kLog) << "the broker is too slow or away: trace records are being dropped "
                                       "(the queue keeps the newest " << config_.limits.max_trace << ")";
                trace_dropped_total_ += dropped;
            }
        }
        if (!next) return;
        int mid = 0;
        const int rc = mosquitto_publish_v5(mosq_, &mid, next->topic.c_str(), static_cast<int>(next->payload.size()),
                                            next->payload.data(), kQos, next->retain, nullptr);
        std::lock_guard<std::mutex> lock(mutex_);
        if (rc == MOSQ_ERR_SUCCESS) {
            queue_.sent(next->id, mid);
            continue;
        }
        queue_.unsend(next->id);
        if (rc == MOSQ_ERR_PAYLOAD_SIZE || rc == MOSQ_ERR_INVAL || rc == MOSQ_ERR_MALFORMED_UTF8 ||
            rc == MOSQ_ERR_OVERSIZE_PACKET) {
            // Never sendable: say so and forget it, or it blocks the queue.
            log::error(kLog) << "cannot publish on " << next->topic << ": " << error_text(rc) << ": dropped";
            queue_.discard(next->id);
            changed_.notify_all();
            continue;
        }
        return;  // the connection is going: the loop notices
    }
}

void BrokerClient::handle_publish(int mid, int reason) {
    std::optional<std::uint64_t> id;
    {
        std::lock_guard<std::mutex> lock(mutex_);
        id = queue_.acknowledged(mid);
    }
    if (reason >= 0x80)
        log::warn(kLog) << "the broker did not take a publication: " << mosquitto_reason_string(reason);
    if (id) changed_.notify_all();
}

void BrokerClient::handle_message(const struct mosquitto_message* message) {
    const auto received = std::chrono::steady_clock::now();
    if (!message || !message->topic) return;
    const std::string topic = message->topic;
    // The broker sends what we subscribed to; a filter is still checked, so
    // that only the application's topics ever reach the handler.
    const bool ours = std::any_of(config_.subscriptions.begin(), config_.subscriptions.end(),
                                  [&](const std::string& filter) { return topic_matches(filter, topic); });
    if (!ours) {
        log::warn(kLog) << "refused a message on " << topic << ": no mqtt_subscribe/1 filter matches it";
        return;
    }
    if (message->payloadlen < 0 || static_cast<std::size_t>(message->payloadlen) > config_.max_payload) {
        log::warn(kLog) << "refused a message on " << topic << ": payload of " << message->payloadlen
                        << " bytes (more than " << config_.max_payload << ")";
        return;
    }
    const std::string payload = message->payload && message->payloadlen > 0
                                    ? std::string(static_cast<const char*>(message->payload),
                                                  static_cast<std::size_t>(message->payloadlen))
                                    : std::string();
    try {
        if (on_message_) on_message_(topic, payload, received);
    } catch (const std::exception& error) {
        // Never into the C library: a bad message costs a log line.
        log::error(kLog) << "message on " << topic << " not handled: " << error.what();
    }
}

void BrokerClient::poll_status(bool force) {
    const auto now = std::chrono::steady_clock::now();
    if (!force && now < next_status_poll_) return;
    next_status_poll_ = now + config_.status_poll;
    StatusReport report;
    {
        std::lock_guard<std::mutex> lock(mutex_);
        if (final_status_) return;
    }
    if (status_source_) {
        try {
            report = status_source_();
        } catch (const std::exception& error) {
            log::debug(kLog) << "no status: " << error.what();
            return;
        }
    }
    std::string payload = status_payload(config_.agent, report);
    if (payload == last_status_) return;
    last_status_ = payload;
    Publication publication;
    publication.kind = Publication::Kind::status;
    publication.topic = config_.status_topic();
    publication.payload = std::move(payload);
    publication.retain = true;
    std::lock_guard<std::mutex> lock(mutex_);
    queue_.push(std::move(publication));
}

void BrokerClient::finish() {
    std::size_t left;
    {
        std::lock_guard<std::mutex> lock(mutex_);
        left = queue_.size();
    }
    const bool open = phase_ != Phase::down && mosq_;
    phase_ = Phase::down;
    if (open) {
        mosquitto_disconnect(mosq_);  // clean: the broker keeps the retained status, not the will
        mosquitto_loop_write(mosq_, 1);
    }
    connected_ = false;
    if (mosq_) {
        mosquitto_destroy(mosq_);
        mosq_ = nullptr;
    }
    if (left) log::warn(kLog) << left << " publication(s) not acknowledged by the broker " << config_.address()
                              << " at the end: lost";
    if (trace_dropped_total_) log::warn(kLog) << trace_dropped_total_ << " trace record(s) were not published";
    changed_.notify_all();
}

}  // namespace indigologd::broker
