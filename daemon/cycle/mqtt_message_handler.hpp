#pragma once
// What a message from the MQTT broker means (issue 16): its payload is read
// by prolog/em/exog_port.pl exactly as a line of the exogenous port is (as
// data, bounded, from the same budget of new names) and must be an
// exogenous action of the domain. Only then is it queued, with source
// `mqtt:TOPIC`; a refused payload is logged and never reaches the cycle.
// Requests to the daemon (halt, pause, ...) are taken on the exogenous port
// only: from the broker they are refused. Runs on the broker's thread,
// which it gives a Prolog engine of its own.
#include <chrono>
#include <memory>
#include <string>

#include "cycle/exog_line_check.hpp"
#include "em/exog_sink.hpp"
#include "exog/line_rate_limiter.hpp"

namespace indigologd::cycle {

class MqttMessageHandler {
public:
    struct Limits {
        std::size_t max_term_chars = 64 * 1024;  // as the port's
        std::size_t max_term_depth = 256;
        // As the port's --exog-rate: a publisher flooding the topics costs
        // refusals (counted in the log), not a queue that grows.
        double messages_per_second = 20000;
        double burst = 20000;
    };
    MqttMessageHandler(em::ExogSink& sink, std::string prolog_dir);
    MqttMessageHandler(em::ExogSink& sink, std::string prolog_dir, Limits limits);
    ~MqttMessageHandler();

    // Gives the calling thread its engine and loads the checker now, not at
    // the first message (call it on the broker's thread). Throws PrologError.
    void prepare();

    // Empty when the payload was queued; else why it was refused (logged).
    std::string handle(const std::string& topic, const std::string& payload,
                       std::chrono::steady_clock::time_point received);

private:
    em::ExogSink& sink_;
    Limits limits_;
    ExogLineCheck check_;
    exog::LineRateLimiter rate_;
    long over_rate_ = 0;  // refused for the rate since the last log line
    std::chrono::steady_clock::time_point over_rate_logged_{};
};

}  // namespace indigologd::cycle
