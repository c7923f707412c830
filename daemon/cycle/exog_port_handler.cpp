#include "cycle/exog_port_handler.hpp"

#include "cycle/wall_time.hpp"

#include "exog/exog_line_text.hpp"
#include "log/log.hpp"
#include "prolog/frame.hpp"
#include "prolog/predicate.hpp"
#include "prolog/prolog_error.hpp"
#include "prolog/terms.hpp"
#include "prolog/thread_engine.hpp"

#include <SWI-Prolog.h>

#include <sstream>

namespace indigologd::cycle {

namespace {

constexpr std::string_view kLog = "exog";

constexpr const char* kRunEnded = "error the run has ended";

}  // namespace

ExogPortHandler::ExogPortHandler(em::ExogSink& sink, CycleControl& control, std::string prolog_dir)
    : ExogPortHandler(sink, control, std::move(prolog_dir), Limits{}) {}

ExogPortHandler::ExogPortHandler(em::ExogSink& sink, CycleControl& control, std::string prolog_dir,
                                 Limits limits)
    : sink_(sink), control_(control), limits_(limits),
      check_(std::move(prolog_dir), limits.max_term_chars, limits.max_term_depth) {}

ExogPortHandler::~ExogPortHandler() = default;

std::string ExogPortHandler::handle_line(std::string_view line,
                                         std::chrono::steady_clock::time_point received) {
    if (sink_.closed()) return kRunEnded;
    // The line is checked first and only then handed on: a refused line
    // never reaches the cycle, so it never interrupts the step being computed.
    const ExogLineCheck::Decision decision = check_.decide(line);
    if (decision.kind == "action") {
        if (!offer(em::ExogEvent::Kind::action, decision.text, received)) return kRunEnded;
        return "ok " + decision.text;
    }
    if (decision.kind == "system") return system_request(decision.text, received);
    log::warn(kLog) << "refused " << exog::line_excerpt(line) << ": " << decision.text;
    return "error " + decision.text;
}


std::string ExogPortHandler::system_request(const std::string& name,
                                            std::chrono::steady_clock::time_point received) {
    if (name == "pause") {
        control_.pause();
        log::info(kLog) << "pause requested on the exogenous port";
        return "ok pause";
    }
    if (name == "resume") {
        control_.resume();
        log::info(kLog) << "resume requested on the exogenous port";
        return "ok resume";
    }
    if (name == "status") return status_reply();
    // halt, abort, debug: requests the cycle obeys whatever the program, in
    // order with the events before them.
    if (!offer(em::ExogEvent::Kind::request, name, received)) return kRunEnded;
    log::info(kLog) << name << " requested on the exogenous port";
    if (name == "halt") control_.release_held_action();
    return "ok " + name;
}

bool ExogPortHandler::offer(em::ExogEvent::Kind kind, const std::string& text,
                            std::chrono::steady_clock::time_point received) {
    em::ExogEvent event;
    event.kind = kind;
    event.text = text;
    event.source = "port";
    event.received = received;
    event.arrived = wall_time_of(received);
    return sink_.offer(std::move(event));
}

std::string ExogPortHandler::status_reply() const {
    const CycleStatus status = control_.status();
    std::ostringstream out;
    out << std::boolalpha << "ok status history=" << status.history_length
        << " pending=" << status.pending_events << " computing=" << status.computing_step
        << " paused=" << status.paused << " waiting=" << status.waiting << " last=[";
    for (std::size_t i = 0; i < status.last_actions.size(); ++i) {
        if (i) out << ',';
        out << status.last_actions[i];
    }
    out << ']';
    return out.str();
}

}  // namespace indigologd::cycle
