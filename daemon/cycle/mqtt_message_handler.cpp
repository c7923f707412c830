#include "cycle/mqtt_message_handler.hpp"

#include "cycle/wall_time.hpp"

#include <SWI-Prolog.h>

#include "exog/exog_line_text.hpp"
#include "log/log.hpp"
#include "prolog/frame.hpp"
#include "prolog/predicate.hpp"
#include "prolog/prolog_error.hpp"
#include "prolog/terms.hpp"
#include "prolog/thread_engine.hpp"

namespace indigologd::cycle {

namespace {


}  // namespace

MqttMessageHandler::MqttMessageHandler(em::ExogSink& sink, std::string prolog_dir)
    : MqttMessageHandler(sink, std::move(prolog_dir), Limits{}) {}

MqttMessageHandler::MqttMessageHandler(em::ExogSink& sink, std::string prolog_dir, Limits limits)
    : sink_(sink), limits_(limits), check_(std::move(prolog_dir), limits.max_term_chars, limits.max_term_depth),
      rate_(limits.messages_per_second, limits.burst) {}

MqttMessageHandler::~MqttMessageHandler() = default;

void MqttMessageHandler::prepare() { check_.prepare(); }

std::string MqttMessageHandler::handle(const std::string& topic, const std::string& payload,
                                       std::chrono::steady_clock::time_point received) {
    const auto refuse = [&](const std::string& why) {
        log::warn("mqtt") << "refused a message on " << topic << ": " << exog::line_excerpt(payload) << ": " << why;
        return why;
    };
    if (sink_.closed()) return refuse("the run has ended");
    if (!rate_.allow(received)) {
        // One line a second at most, however fast the flood.
        ++over_rate_;
        if (received - over_rate_logged_ >= std::chrono::seconds(1)) {
            log::warn("mqtt") << "refused " << over_rate_ << " message(s) beyond " << limits_.messages_per_second
                              << " a second (last on " << topic << ")";
            over_rate_ = 0;
            over_rate_logged_ = received;
        }
        return "more than " + std::to_string(static_cast<long>(limits_.messages_per_second)) + " messages a second";
    }
    const ExogLineCheck::Decision decision = check_.decide(payload);
    const std::string& kind = decision.kind;
    const std::string& text = decision.text;
    if (kind == "system")
        return refuse("`" + text + "` is a request to the daemon, taken on the exogenous port only");
    if (kind != "action") return refuse(text);
    em::ExogEvent event;
    event.kind = em::ExogEvent::Kind::action;
    event.text = text;
    event.source = "mqtt:" + topic;
    event.received = received;
    event.arrived = wall_time_of(received);
    if (!sink_.offer(std::move(event))) return refuse("the run has ended");
    log::debug("mqtt") << "queued " << text << " from " << topic;
    return {};
}

}  // namespace indigologd::cycle
