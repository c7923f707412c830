#include "cycle/cycle.hpp"

#include <chrono>
#include <cmath>

#include "cycle/failure_reason.hpp"
#include "log/log.hpp"
#include "prolog/frame.hpp"
#include "prolog/prolog_error.hpp"
#include "prolog/terms.hpp"

namespace indigologd::cycle {

using prolog::Frame;
using prolog::PrologError;
using prolog::text_of;

namespace {

constexpr std::size_t kRecentActions = 10;

// H1 is [A|H]: the step added action A to history H.
bool added_action(term_t history, term_t next_history, term_t action) {
    term_t tail = PL_new_term_ref();
    if (!PL_get_list(next_history, action, tail)) return false;
    return PL_compare(tail, history) == 0;  // the same cell: O(1)
}

bool call_with(const prolog::Predicate& predicate, term_t first) {
    term_t args = PL_new_term_refs(1);
    prolog::put(args, first);
    return predicate.call(args);
}

void put_program(term_t out, const char* text) { prolog::parse_term(text, out); }

}  // namespace

Cycle::Cycle(em::ActionExecutor& executor, trace::TraceWriter& trace, ExogQueue& queue)
    : executor_(executor), trace_(trace), queue_(queue) {}

RunStatus Cycle::run(const CycleOptions& options) {
    options_ = options;
    // The configuration lives in this outermost frame for the whole run.
    // Each iteration replaces the two references and closes its own frame
    // keeping the new terms; what the old ones pointed to is left to
    // Prolog's garbage collector, so nothing is copied per step.
    Frame run_frame;
    program_ = PL_new_term_ref();
    history_ = PL_new_term_ref();
    PL_put_nil(history_);
    if (!initialize_db_.call(0)) throw PrologError("the projector's initializeDB/0 failed");
    start_main_program(true);
    log::info("cycle") << "running " << text_of(program_);

    RunStatus status = RunStatus::error;
    std::string reason;  // why the run failed or faulted: the `end` record's `reason`
    try {
        while (iterate(status)) {
        }
    } catch (const PrologError& error) {
        log::error("cycle") << "runtime fault: " << error.what();
        status = RunStatus::error;
        reason = fault_reason(error.what(), program_, history_);
    } catch (const std::exception& error) {
        log::error("cycle") << "runtime fault: " << error.what();
        status = RunStatus::error;
        reason = error.what();
    }
    if (status == RunStatus::failed) {
        reason = failure_reason(program_, history_);
        log::error("cycle") << "no step possible and the program is not final: " << reason;
    }
    log::info("cycle") << "run ended: " << to_string(status) << " after "
                       << history_length_.load() << " actions";
    if (on_finished_) {
        try {
            on_finished_();
        } catch (const std::exception& error) {
            log::warn("cycle") << "at the end of the run: " << error.what();
        }
    }
    if (reason.empty())
        trace_.end(text_of(program_), to_string(status), history_length_.load());
    else
        trace_.record("end", {{"term", text_of(program_)}, {"status", to_string(status)},
                              {"history_length", history_length_.load()}, {"reason", reason}});
    try {
        finalize_db_.call(0);
    } catch (const PrologError& error) {
        log::warn("cycle") << "finalizeDB/0: " << error.what();
    }
    return status;
}

void Cycle::start_main_program(bool as_given) {
    Frame frame;
    frame.keep();
    term_t args = PL_new_term_refs(3);
    PL_put_atom_chars(args, options_.controller.c_str());
    PL_put_atom_chars(args + 1, as_given ? options_.program.c_str() : "");
    if (!main_program_.call(args)) throw PrologError("no program to run");
    prolog::put(program_, args + 2);
    PL_put_nil(history_);
}

bool Cycle::iterate(RunStatus& status) {
    if (stop_requested()) {
        status = RunStatus::halted;
        return false;
    }
    hold_while_paused();
    if (stop_requested()) {
        status = RunStatus::halted;
        return false;
    }
    // Keeps its bindings: program_ and history_ end up pointing into it.
    Frame frame;
    frame.keep();
    roll_forward(must_roll_);
    absorb_exogenous_events();
    term_t next_program = PL_new_term_ref();
    term_t next_history = PL_new_term_ref();
    switch (compute_step(next_program, next_history)) {
        case StepKind::final:
            status = RunStatus::final;
            return false;
        case StepKind::failed:
            status = RunStatus::failed;
            return false;
        case StepKind::interrupted:
            return true;  // same configuration; the events enter the history next
        case StepKind::trans:
            return act(next_program, next_history);
    }
    return false;
}

void Cycle::roll_forward(const prolog::Predicate& condition) {
    if (!call_with(condition, history_)) return;
    term_t args = PL_new_term_refs(2);
    prolog::put(args, history_);
    if (!roll_db_.call(args)) throw PrologError("the projector's roll_db/2 failed");
    prolog::put(history_, args + 1);
    log::debug("cycle") << "rolled the database forward";
}

void Cycle::absorb_exogenous_events() {
    for (em::ExogEvent& event : queue_.take_all()) {
        term_t action = PL_new_term_ref();
        try {
            prolog::parse_term(event.text, action);
        } catch (const PrologError& error) {
            log::warn("cycle") << "dropped exogenous event from " << event.source << ": "
                               << error.what();
            continue;
        }
        if (event.kind == em::ExogEvent::Kind::device_code) {
            term_t args = PL_new_term_refs(2);
            prolog::put(args, action);
            if (!exog_from_code_.call(args)) {
                log::warn("cycle") << "dropped unknown exogenous code " << event.text << " from "
                                   << event.source;
                continue;
            }
            action = args + 1;
        }
        term_t extended = PL_new_term_ref();
        prolog::cons(extended, action, history_);
        prolog::put(history_, extended);
        // Port events arrive in canonical (writeq) text already.
        std::string text = event.kind == em::ExogEvent::Kind::action ? event.text : text_of(action);
        // One line per event would flood the log under a burst: the trace has them all.
        log::debug("cycle") << "exogenous " << text << " (" << event.source << ")";
        if (interrupt_to_record_) record_interrupt(event, text);
        trace_.exog(text, event.source, event.arrived);
        note_action(text);
    }
}

Cycle::StepKind Cycle::compute_step(term_t next_program, term_t next_history) {
    if (!queue_.begin_step(interrupt_)) return StepKind::interrupted;  // absorb them first
    try {
        term_t final_args = PL_new_term_refs(2);
        prolog::put(final_args, program_);
        prolog::put(final_args + 1, history_);
        if (final_.call(final_args)) {
            queue_.end_step(interrupt_);
            return StepKind::final;
        }
        term_t trans_args = PL_new_term_refs(4);
        prolog::put(trans_args, program_);
        prolog::put(trans_args + 1, history_);
        bool moved = trans_.call(trans_args);
        queue_.end_step(interrupt_);
        if (!moved) return StepKind::failed;
        prolog::put(next_program, trans_args + 2);
        prolog::put(next_history, trans_args + 3);
        return StepKind::trans;
    } catch (const PrologError& error) {
        queue_.end_step(interrupt_);
        if (!error.interrupted()) throw;
        note_interrupt();
        return StepKind::interrupted;
    }
}

bool Cycle::act(term_t next_program, term_t next_history) {
    term_t action = PL_new_term_ref();
    if (!added_action(history_, next_history, action)) {
        prolog::put(program_, next_program);
        prolog::put(history_, next_history);
        return true;
    }
    int arity = 0;
    const std::string name = prolog::functor_name(action, &arity);
    auto is = [&](const char* system, int n) { return arity == n && name == system; };

    if (is("sim", 1) || is("wait", 0) || is("debug_exec", 0) || is("halt_exec", 0) ||
        is("abort_exec", 0) || is("break_exec", 0) || is("pause_exec", 0) ||
        is("reset_exec", 0)) {
        trace_.system(text_of(action));
        prolog::put(program_, next_program);  // the action itself stays out of the history
    }
    if (is("sim", 1)) return true;
    if (is("wait", 0)) {
        wait_for_exogenous_event();
        return true;
    }
    if (is("debug_exec", 0)) {
        snapshot(history_);
        drop_from_history(history_, "debug", history_);
        return true;
    }
    if (is("halt_exec", 0)) {
        PL_put_nil(program_);
        return true;
    }
    if (is("abort_exec", 0)) {
        put_program(program_, "?(false)");
        return true;
    }
    if (is("break_exec", 0) || is("pause_exec", 0)) {
        drop_from_history(history_, "pause", history_);
        log::info("cycle") << "paused by the program; resume on the exogenous port";
        paused_ = true;
        return true;
    }
    if (is("reset_exec", 0)) {
        log::info("cycle") << "reset: restarting the main program";
        finalize_db_.call(0);
        if (!initialize_db_.call(0)) throw PrologError("the projector's initializeDB/0 failed");
        start_main_program(false);  // reset restarts proc(main, _), as the manual says
        return true;
    }
    if (is("stop_interrupts", 0) || call_with(system_action_, action)) {
        std::string text = text_of(action);
        trace_.system(text);
        note_action(text);
        prolog::put(program_, next_program);
        prolog::put(history_, next_history);
        return true;
    }
    term_t after_action = PL_new_term_ref();
    execute_domain_action(action, next_history, after_action);
    prolog::put(program_, next_program);
    prolog::put(history_, after_action);
    return true;
}

void Cycle::execute_domain_action(term_t action, term_t history_with_action, term_t next_history) {
    term_t route = PL_new_term_refs(3);
    prolog::put(route, action);
    if (!action_route_.call(route)) throw PrologError("no route for action " + text_of(action));
    term_t sensing_args = PL_new_term_refs(2);
    prolog::put(sensing_args, action);

    em::ActionOrder order;
    char* device = nullptr;
    order.device = PL_get_atom_chars(route + 1, &device) ? device : text_of(route + 1, false);
    order.action = text_of(action);
    // Most actions are their own code: print the term once (writeq is the
    // dearest part of routing).
    order.code = PL_compare(route + 2, action) == 0 ? order.action : text_of(route + 2);
    order.sensing = sensing_.call(sensing_args);

    em::ActionOutcome result = executor_.execute(order);
    note_action(order.action);

    std::string outcome = result.outcome;
    term_t value = PL_new_term_ref();
    if (order.sensing && !result.failed()) {
        try {
            prolog::parse_term(result.outcome, value);
        } catch (const PrologError& error) {
            log::error("cycle") << "unreadable sensing outcome for " << order.action << " from "
                                << result.device << ": " << error.what();
            outcome = "failed";
        }
    }
    if (outcome == "failed") {
        log::warn("cycle") << "action " << result.number << " " << order.action << " failed ("
                           << result.device << ")";
        trace_.action(order.action, result.device, result.number, std::string("failed"));
        // As the manual says: failed(A) and then abort enter the history; the
        // program's system interrupts decide what to do.
        term_t failed = PL_new_term_ref();
        term_t abort = PL_new_term_ref();
        if (!PL_unify_term(failed, PL_FUNCTOR_CHARS, "failed", 1, PL_TERM, action))
            throw PrologError("out of stack");
        PL_put_atom_chars(abort, "abort");
        term_t with_failed = PL_new_term_ref();
        prolog::cons(with_failed, failed, history_with_action);
        prolog::cons(next_history, abort, with_failed);
        auto now = std::chrono::system_clock::now();
        for (term_t exog : {failed, abort}) {
            std::string text = text_of(exog);
            trace_.exog(text, "internal", now);
            note_action(text);
        }
        return;
    }
    if (!order.sensing) {
        log::info("cycle") << "action " << result.number << ": " << order.action << " ["
                           << result.device << "]";
        trace_.action(order.action, result.device, result.number, std::nullopt);
        prolog::put(next_history, history_with_action);
        return;
    }
    term_t translate = PL_new_term_refs(3);
    prolog::put(translate, action);
    prolog::put(translate + 1, value);
    if (!sensing_value_.call(translate)) prolog::put(translate + 2, value);
    std::string reading = text_of(translate + 2);
    log::info("cycle") << "action " << result.number << ": " << order.action << " -> " << reading
                       << " [" << result.device << "]";
    trace_.action(order.action, result.device, result.number, reading);
    term_t sensed = PL_new_term_refs(4);
    prolog::put(sensed, action);
    prolog::put(sensed + 1, history_with_action);
    prolog::put(sensed + 2, translate + 2);
    if (!handle_sensing_.call(sensed))
        throw PrologError("handle_sensing/4 failed for " + order.action + " = " + reading);
    prolog::put(next_history, sensed + 3);
}

void Cycle::note_interrupt() {
    // The event that caused it may still be being checked (announced by
    // the port): its record is written when it enters the history.
    interrupted_at_ = std::chrono::steady_clock::now();
    interrupt_to_record_ = true;
    log::debug("cycle") << "step interrupted";
}

void Cycle::record_interrupt(const em::ExogEvent& cause, const std::string& text) {
    interrupt_to_record_ = false;
    if (cause.received > interrupted_at_ || !trace_.enabled()) return;  // not its cause
    auto us = [](auto from, auto to) {
        return std::round(std::chrono::duration<double, std::micro>(to - from).count() * 10) / 10;
    };
    // From the moment the line was read to the moment the step was left,
    // and to the moment the event is in the history.
    trace_.record("interrupt", {{"term", text},
                                {"source", cause.source},
                                {"latency_us", us(cause.received, interrupted_at_)},
                                {"queued_after_us", us(cause.received, cause.queued)},
                                {"in_history_after_us", us(cause.received, std::chrono::steady_clock::now())}});
}

void Cycle::wait_for_exogenous_event() {
    // Idle time: a good moment for an optional roll forward.
    roll_forward(can_roll_);
    if (queue_.size() == 0) log::info("cycle") << "waiting for an exogenous action";
    waiting_ = true;
    queue_.wait_for_event([this] { return stop_requested(); });
    waiting_ = false;
}

void Cycle::hold_while_paused() {
    if (!paused_) return;
    log::info("cycle") << "paused";
    queue_.wait_while([this] { return paused_.load() && !stop_requested(); });
    if (!stop_requested()) log::info("cycle") << "resumed";
}

void Cycle::snapshot(term_t history) {
    Frame frame;
    std::string program = text_of(program_);
    std::string past = text_of(history);
    log::info("debug") << "program: " << program;
    log::info("debug") << "history: " << past;
    nlohmann::ordered_json fluents = nlohmann::ordered_json::array();
    try {
        term_t args = PL_new_term_refs(2);
        prolog::put(args, history);
        if (debug_snapshot_.call(args)) {
            term_t tail = PL_copy_term_ref(args + 1);
            term_t pair = PL_new_term_ref();
            while (PL_get_list(tail, pair, tail)) {
                std::string text = text_of(pair);
                log::info("debug") << "  " << text;
                fluents.push_back(text);
            }
        }
    } catch (const PrologError& error) {
        log::warn("debug") << "no fluent snapshot: " << error.what();
    }
    trace_.record("debug", {{"term", "debug_exec"},
                            {"program", program},
                            {"history", past},
                            {"fluents", fluents}});
}

void Cycle::drop_from_history(term_t history, const char* request, term_t out) {
    term_t args = PL_new_term_refs(3);
    prolog::put(args, history);
    PL_put_atom_chars(args + 1, request);
    if (!history_without_.call(args)) throw PrologError("history_without/3 failed");
    prolog::put(out, args + 2);
}

void Cycle::note_action(const std::string& text, long count) {
    history_length_ += count;
    std::lock_guard<std::mutex> lock(recent_mutex_);
    recent_actions_.push_front(text);
    if (recent_actions_.size() > kRecentActions) recent_actions_.pop_back();
}

void Cycle::request_stop() {
    stop_ = true;
    queue_.notify(true);
}

void Cycle::pause() {
    paused_ = true;
    queue_.notify();
}

void Cycle::resume() {
    paused_ = false;
    queue_.notify();
}

CycleStatus Cycle::status() const {
    CycleStatus status;
    status.history_length = history_length_.load();
    status.pending_events = queue_.size();
    status.computing_step = interrupt_.step_active();
    status.paused = paused_.load();
    status.waiting = waiting_.load();
    std::lock_guard<std::mutex> lock(recent_mutex_);
    status.last_actions.assign(recent_actions_.begin(), recent_actions_.end());
    return status;
}

}  // namespace indigologd::cycle
