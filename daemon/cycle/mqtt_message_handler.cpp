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

void ensure_engine() {
    thread_local prolog::ThreadEngine engine;
    (void)engine;
}

}  // namespace

struct MqttMessageHandler::Prolog {
    prolog::Predicate use_module{"user", "use_module", 1};
    prolog::Predicate exog_line{"exog_port", "exog_line", 4};
};

MqttMessageHandler::MqttMessageHandler(em::ExogSink& sink, std::string prolog_dir)
    : MqttMessageHandler(sink, std::move(prolog_dir), Limits{}) {}

MqttMessageHandler::MqttMessageHandler(em::ExogSink& sink, std::string prolog_dir, Limits limits)
    : sink_(sink), prolog_dir_(std::move(prolog_dir)), limits_(limits),
      rate_(limits.messages_per_second, limits.burst) {}

MqttMessageHandler::~MqttMessageHandler() = default;

void MqttMessageHandler::prepare() {
    ensure_engine();
    if (prolog_) return;
    auto lookups = std::make_unique<Prolog>();
    prolog::Frame frame;
    term_t file = PL_new_term_ref();
    const std::string path = prolog_dir_ + "/em/exog_port.pl";
    PL_put_atom_chars(file, path.c_str());
    if (!lookups->use_module.call(file)) throw prolog::PrologError("cannot load " + path);
    prolog_ = std::move(lookups);
}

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
    prepare();
    std::string kind, text;
    {
        prolog::Frame frame;
        term_t args = PL_new_term_refs(4);
        if (!PL_put_chars(args, PL_STRING | REP_UTF8, payload.size(), payload.data()))
            throw prolog::PrologError("Prolog is out of stack");
        term_t options = PL_new_term_ref();
        const std::string list = "[max_length(" + std::to_string(limits_.max_term_chars) + "),max_depth(" +
                                 std::to_string(limits_.max_term_depth) + ")]";
        prolog::parse_term(list, options);
        prolog::put(args + 3, options);
        if (!prolog_->exog_line.call(args)) throw prolog::PrologError("exog_port:exog_line/4 failed");
        kind = prolog::atomic_text(args + 1);
        text = prolog::atomic_text(args + 2);
    }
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
