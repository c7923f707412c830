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

// One engine per thread that calls the handler, for that thread's lifetime
// (PL_thread_destroy_engine must run on the thread that attached).
void ensure_engine() {
    thread_local prolog::ThreadEngine engine;
    (void)engine;
}

void put_string(term_t term, std::string_view text) {
    if (!PL_put_chars(term, PL_STRING | REP_UTF8, text.size(), text.data())) {
        throw prolog::PrologError("Prolog is out of stack");
    }
}

// exog_line/4 options: [max_length(L), max_depth(D)].
void put_options(term_t list, std::size_t max_length, std::size_t max_depth) {
    static const functor_t length_f = PL_new_functor(PL_new_atom("max_length"), 1);
    static const functor_t depth_f = PL_new_functor(PL_new_atom("max_depth"), 1);
    term_t length = PL_new_term_ref();
    term_t depth = PL_new_term_ref();
    term_t tail = PL_new_term_ref();
    PL_put_nil(tail);
    if (!PL_unify_term(length, PL_FUNCTOR, length_f, PL_INT64, static_cast<int64_t>(max_length)) ||
        !PL_unify_term(depth, PL_FUNCTOR, depth_f, PL_INT64, static_cast<int64_t>(max_depth))) {
        throw prolog::PrologError("Prolog is out of stack");
    }
    prolog::cons(tail, depth, tail);
    prolog::cons(tail, length, tail);
    prolog::put(list, tail);
}

constexpr const char* kRunEnded = "error the run has ended";

}  // namespace

struct ExogPortHandler::Prolog {
    prolog::Predicate use_module{"user", "use_module", 1};
    prolog::Predicate exog_line{"exog_port", "exog_line", 4};
};

ExogPortHandler::ExogPortHandler(em::ExogSink& sink, CycleControl& control, std::string prolog_dir)
    : ExogPortHandler(sink, control, std::move(prolog_dir), Limits{}) {}

ExogPortHandler::ExogPortHandler(em::ExogSink& sink, CycleControl& control, std::string prolog_dir,
                                 Limits limits)
    : sink_(sink), control_(control), prolog_dir_(std::move(prolog_dir)), limits_(limits) {}

ExogPortHandler::~ExogPortHandler() = default;

std::string ExogPortHandler::handle_line(std::string_view line,
                                         std::chrono::steady_clock::time_point received) {
    if (sink_.closed()) return kRunEnded;
    // The line is checked first and only then handed on: a refused line
    // never reaches the cycle, so it never interrupts the step being computed.
    const Decision decision = decide(line);
    if (decision.kind == "action") {
        if (!offer(em::ExogEvent::Kind::action, decision.text, received)) return kRunEnded;
        return "ok " + decision.text;
    }
    if (decision.kind == "system") return system_request(decision.text, received);
    log::warn(kLog) << "refused " << exog::line_excerpt(line) << ": " << decision.text;
    return "error " + decision.text;
}

ExogPortHandler::Decision ExogPortHandler::decide(std::string_view line) {
    ensure_engine();
    if (!prolog_) {
        auto lookups = std::make_unique<Prolog>();
        prolog::Frame frame;
        term_t file = PL_new_term_ref();
        const std::string path = prolog_dir_ + "/em/exog_port.pl";
        PL_put_atom_chars(file, path.c_str());
        if (!lookups->use_module.call(file)) throw prolog::PrologError("cannot load " + path);
        prolog_ = std::move(lookups);
    }
    prolog::Frame frame;
    term_t args = PL_new_term_refs(4);
    put_string(args, line);
    put_options(args + 3, limits_.max_term_chars, limits_.max_term_depth);
    if (!prolog_->exog_line.call(args)) {
        // exog_line/4 is det by contract; failing is a bug on our side.
        throw prolog::PrologError("exog_port:exog_line/4 failed");
    }
    return {prolog::atomic_text(args + 1), prolog::atomic_text(args + 2)};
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
