#include "cycle/cycle.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <thread>

#include "cycle/failure_reason.hpp"
#include "cycle/plain_term.hpp"
#include "cycle/plain_term_line.hpp"
#include "em/internal_device.hpp"
#include "journal/cycle_journal.hpp"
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

// An event's text into its term. Port events come in writeq text, most of
// it plain (`ping(12)`): read without Prolog's reader, on the path of every
// event to the agent.
void put_event_term(const std::string& text, term_t out) {
    constexpr std::size_t kMaxPlainDepth = 64;
    if (std::optional<PlainTermLine> plain = PlainTermLine::read(text, kMaxPlainDepth)) {
        if (put_plain_term(*plain, out)) return;
        PL_put_variable(out);  // out of stack: the reader reports it
    }
    prolog::parse_term(text, out);
}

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
    try {
        if (!initialize_db_.call(0)) throw PrologError("the projector's initializeDB/0 failed");
        start_main_program(true);
        restore_from_snapshot();
        decide_routing();
    } catch (...) {
        queue_.close();  // no run: the port takes no event it could not keep
        throw;
    }
    log::info("cycle") << "running " << text_of(program_);

    RunStatus status = RunStatus::error;
    std::string reason;  // why the run failed or faulted: the `end` record's `reason`
    try {
        while (iterate(status)) publish_to_inspector();
    } catch (const PrologError& error) {
        // A stop request unwinds whatever Prolog was doing (halt/0 called by
        // the application throws out of its goal): the run was stopped.
        if (stop_requested()) {
            log::debug("cycle") << "stopped in Prolog: " << error.what();
            status = RunStatus::halted;
        } else {
            log::error("cycle") << "runtime fault: " << error.what();
            status = RunStatus::error;
            reason = fault_reason(error.what(), program_, history_);
        }
    } catch (const std::exception& error) {
        log::error("cycle") << "runtime fault: " << error.what();
        status = RunStatus::error;
        reason = error.what();
    }
    if (status == RunStatus::failed) {
        reason = failure_reason(program_, history_);
        log::error("cycle") << "no step possible and the program is not final: " << reason;
    }
    absorb_accepted_at_end();
    if (journal_) {
        try {
            journal_->end(to_string(status));
        } catch (const std::exception& error) {
            log::error("journal") << error.what();
        }
    }
    log::info("cycle") << "run ended: " << to_string(status) << " after " << domain_actions_
                       << " domain actions; history: " << history_length_.load() << " entries ("
                       << exogenous_entries_ << " exogenous, " << system_entries_ << " system)"
                       << (system_handled_ ? "; " + std::to_string(system_handled_) + " system actions handled" : "");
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
    if (journal_ && !replay_end_seen_ && !journal_->replaying()) {
        // Paused when it crashed (or stopped): paused again, as it was left.
        replay_end_seen_ = true;
        if (journal_->paused_at_crash() && !paused_) {
            log::info("journal") << "the run was paused when it stopped: paused again; resume on the exogenous port";
            paused_ = true;
        }
    }
    hold_while_paused();
    if (stop_requested()) {
        status = RunStatus::halted;
        return false;
    }
    // Keeps its bindings: program_ and history_ end up pointing into it.
    Frame frame;
    frame.keep();
    if (!roll_forward(must_roll_)) {
        status = RunStatus::halted;
        return false;
    }
    compact_journal();  // here the history is short, and no event is half-taken
    absorb_exogenous_events();
    if (halt_requested_) {
        log::info("cycle") << "halt requested on the exogenous port: ending the run";
        status = RunStatus::halted;
        return false;
    }
    if (abort_requested_) {
        // As abort_exec: the program becomes ?(false), and the run fails.
        abort_requested_ = false;
        log::info("cycle") << "abort requested on the exogenous port: aborting the program";
        put_program(program_, "?(false)");
        paused_ = false;
    }
    if (paused_) return true;  // woken only to obey a request (debug): pause again
    term_t next_program = PL_new_term_ref();
    term_t next_history = PL_new_term_ref();
    switch (compute_step(next_program, next_history)) {
        case StepKind::final:
            status = RunStatus::final;
            return false;
        case StepKind::failed:
            // Stopped during the step (Prolog's halt reached from a module
            // is cancelled and fails where it was called): not a failure.
            status = stop_requested() ? RunStatus::halted : RunStatus::failed;
            return false;
        case StepKind::interrupted:
            return true;  // same configuration; the events enter the history next
        case StepKind::trans: {
            ++step_;
            const bool go_on = act(next_program, next_history);
            if (single_step_.exchange(false)) paused_ = true;  // the inspector's `step`
            return go_on;
        }
    }
    return false;
}

bool Cycle::roll_forward(const prolog::Predicate& condition) {
    if (!call_with(condition, history_)) return true;
    term_t args = PL_new_term_refs(2);
    prolog::put(args, history_);
    // A stop request (SIGTERM) may abort a roll: through a large batch of
    // events a roll can take minutes (an effect that appends to a list is
    // linear in it). An event may not: it would leave the database half
    // rolled for the steps that follow. The run ends after an aborted
    // roll, and nothing evaluates the database again (no step, no snapshot).
    bool rolled = false;
    queue_.begin_stoppable(interrupt_);
    if (stop_requested()) {  // asked before the roll could be aborted: not begun
        queue_.end_stoppable(interrupt_);
        return false;
    }
    try {
        rolled = roll_db_.call(args);
        queue_.end_stoppable(interrupt_);
    } catch (const PrologError& error) {
        queue_.end_stoppable(interrupt_);
        if (!error.interrupted()) throw;
        log::info("cycle") << "stop requested while rolling the database forward: the roll is abandoned";
        return false;
    }
    if (!rolled) throw PrologError("the projector's roll_db/2 failed");
    prolog::put(history_, args + 1);
    log::debug("cycle") << "rolled the database forward";
    return true;
}

bool Cycle::absorb_exogenous_events() {
    if (journal_ && journal_->replaying()) return absorb(journal_->replay_events(step_), true);
    return absorb(queue_.take_all());
}

bool Cycle::absorb(std::vector<em::ExogEvent> events, bool from_journal) {
    bool entered = false;
    std::vector<em::ExogEvent> journaled;  // as they enter the history
    int by_program = -1;  // does the program obey requests itself? (-1: not looked at yet)
    for (em::ExogEvent& event : events) {
        if (event.kind == em::ExogEvent::Kind::request && by_program < 0)
            by_program = has_system_interrupts(program_) ? 1 : 0;
        if (event.kind == em::ExogEvent::Kind::request && event.text == "debug" &&
            (by_program == 0 || paused_)) {
            // Served here, in order: the snapshot shows the events before it.
            // A program with system interrupts that is not paused gets it in
            // its history instead, and its debug_exec writes the snapshot.
            if (interrupt_to_record_) record_interrupt(event, event.text);
            snapshot(history_);
            continue;
        }
        term_t action = PL_new_term_ref();
        try {
            put_event_term(event.text, action);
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
        // halt and abort from the port enter the history. A program with
        // system interrupts obeys them itself at its next step (halt_exec,
        // abort_exec), so a pause must not hold them; any other program is
        // ended (halt) or failed (abort) by the cycle.
        if (event.kind == em::ExogEvent::Kind::request && event.text != "debug") {
            if (by_program == 1) {
                paused_ = false;
            } else if (event.text == "halt") {
                halt_requested_ = true;
            } else if (event.text == "abort") {
                abort_requested_ = true;
            }
        }
        term_t extended = PL_new_term_ref();
        prolog::cons(extended, action, history_);
        prolog::put(history_, extended);
        // Port events arrive in canonical (writeq) text already.
        std::string text = event.kind == em::ExogEvent::Kind::device_code ? text_of(action) : event.text;
        ++exogenous_entries_;
        note_action(text);
        entered = true;
        if (from_journal) continue;
        log::info("cycle") << "exogenous " << text << " from " << event.source << " entered the history";
        if (interrupt_to_record_) record_interrupt(event, text);
        trace_.exog(text, event.source, event.arrived);
        if (journal_) {
            em::ExogEvent entry;
            entry.text = text;
            entry.source = event.source;
            entry.journal_id = event.journal_id;
            journaled.push_back(std::move(entry));
        }
    }
    if (journal_) journal_->absorbed(step_, journaled);
    return entered;
}

bool Cycle::has_system_interrupts(term_t program) {
    // prioritized_interrupts(L) puts the system interrupts first (congolog.pl)
    // and they stay in the program it becomes: interrupt(haveExecuted(halt), _).
    static const functor_t prioritized = PL_new_functor(PL_new_atom("prioritized_interrupts"), 1);
    static const functor_t interrupt = PL_new_functor(PL_new_atom("interrupt"), 2);
    static const functor_t have_executed = PL_new_functor(PL_new_atom("haveExecuted"), 1);
    static const atom_t halt = PL_new_atom("halt");
    Frame frame;
    std::vector<term_t> pending{PL_copy_term_ref(program)};
    term_t condition = PL_new_term_ref();
    term_t request = PL_new_term_ref();
    while (!pending.empty()) {
        term_t term = pending.back();
        pending.pop_back();
        if (PL_is_functor(term, prioritized)) return true;
        atom_t name;
        if (PL_is_functor(term, interrupt) && PL_get_arg(1, term, condition) &&
            PL_is_functor(condition, have_executed) && PL_get_arg(1, condition, request) &&
            PL_get_atom(request, &name) && name == halt)
            return true;
        size_t arity = 0;
        if (!PL_get_name_arity(term, nullptr, &arity)) continue;
        for (size_t i = 1; i <= arity; ++i) {
            term_t arg = PL_new_term_ref();
            if (PL_get_arg(i, term, arg) && PL_is_compound(arg)) pending.push_back(arg);
        }
    }
    return false;
}

void Cycle::absorb_accepted_at_end() {
    // From now on the port answers `error the run has ended`; what it has
    // answered `ok` is still pending here and goes into the history (and
    // the trace) before the end record.
    std::vector<em::ExogEvent> rest = queue_.close();
    if (rest.empty()) return;
    try {
        Frame frame;
        frame.keep();
        absorb(std::move(rest));
    } catch (const std::exception& error) {
        log::error("cycle") << "events accepted at the end of the run could not enter the history: "
                            << error.what();
    }
}

Cycle::StepKind Cycle::compute_step(term_t next_program, term_t next_history) {
    if (journal_) {
        seed_random_choices();
        // A replayed step is not interrupted: what arrives meanwhile waits
        // for the live run (the journal says what entered the history here).
        if (journal_->replaying()) return query_step(next_program, next_history);
    }
    if (!queue_.begin_step(interrupt_)) return StepKind::interrupted;  // absorb them first
    struct Watched {  // the watcher reports a step thinking for long
        LongStepWatch& watch;
        explicit Watched(LongStepWatch& w) : watch(w) { watch.begin(); }
        ~Watched() { watch.end(); }
    } watched(step_watch_);
    if (feed_) feed_->step_started();
    bool counted = false;
    struct Fed {  // the inspector learns the step's think time
        InspectorFeed* feed;
        bool& counted;
        ~Fed() {
            if (feed) feed->step_ended(counted);
        }
    } fed{feed_, counted};
    try {
        const StepKind kind = query_step(next_program, next_history);
        queue_.end_step(interrupt_);
        counted = true;
        return kind;
    } catch (const PrologError& error) {
        queue_.end_step(interrupt_);
        if (!error.interrupted()) throw;
        note_interrupt();
        return StepKind::interrupted;
    }
}

Cycle::StepKind Cycle::query_step(term_t next_program, term_t next_history) {
    // final/2, then trans/4, in one query (transfinal:next_step/5).
    term_t args = PL_new_term_refs(5);
    prolog::put(args, program_);
    prolog::put(args + 1, history_);
    if (!next_step_.call(args)) return StepKind::failed;
    static const atom_t final_kind = PL_new_atom("final");
    atom_t kind = 0;
    if (PL_get_atom(args + 2, &kind) && kind == final_kind) return StepKind::final;
    prolog::put(next_program, args + 3);
    prolog::put(next_history, args + 4);
    return StepKind::trans;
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
        ++system_handled_;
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
        // The resume that ended it is not journaled: a replay does not pause.
        if (journal_ && journal_->replaying()) return true;
        log::info("cycle") << "paused by the program; resume on the exogenous port";
        journal_control("pause");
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
    if ((is("stop_interrupts", 0) || call_with(system_action_, action)) &&
        !call_with(application_action_, action)) {
        std::string text = text_of(action);
        trace_.system(text);
        if (journal_ && !journal_->replaying()) journal_->system(step_, text);
        ++system_entries_;
        note_action(text);
        prolog::put(program_, next_program);
        prolog::put(history_, next_history);
        return true;
    }
    term_t after_action = PL_new_term_ref();
    if (!execute_domain_action(action, next_history, after_action)) return true;  // not executed: step again
    prolog::put(program_, next_program);
    prolog::put(history_, after_action);
    return true;
}

em::ActionOrder Cycle::order_for(term_t action) {
    em::ActionOrder order;
    functor_t name = 0;
    const bool by_name = routes_by_name_ && PL_get_functor(action, &name);
    const auto known = by_name ? device_by_name_.find(name) : device_by_name_.end();
    if (known != device_by_name_.end()) {
        order.device = known->second;
        order.action = action_writer_.text(action);
        order.code = order.action;  // routed by name: its own code
    } else {
        term_t route = PL_new_term_refs(3);
        prolog::put(route, action);
        if (!action_route_.call(route)) throw PrologError("no route for action " + text_of(action));
        char* device = nullptr;
        order.device = PL_get_atom_chars(route + 1, &device) ? device : text_of(route + 1, false);
        // Prolog's writer was the dearest part of routing: most actions are
        // written without it, and most are their own code (written once).
        order.action = action_writer_.text(action);
        order.code = PL_compare(route + 2, action) == 0 ? order.action : action_writer_.text(route + 2);
        constexpr std::size_t kMaxRoutedNames = 10000;
        if (by_name && device_by_name_.size() < kMaxRoutedNames) device_by_name_.emplace(name, order.device);
    }
    if (may_sense_) {
        term_t sensing_args = PL_new_term_refs(2);
        prolog::put(sensing_args, action);
        order.sensing = sensing_.call(sensing_args);
    }
    return order;
}

void Cycle::decide_routing() {
    // The application, the --route table and the projector are all loaded
    // by now; they are not expected to change while the run goes on.
    routes_by_name_ = routes_by_name_query_.call(0);
    may_sense_ = may_sense_query_.call(0);
    device_by_name_.clear();
    log::debug("cycle") << "routing " << (routes_by_name_ ? "by action name" : "per action")
                        << (may_sense_ ? "" : "; no sensing actions");
}

bool Cycle::execute_domain_action(term_t action, term_t history_with_action, term_t next_history) {
    const em::ActionOrder order = order_for(action);
    em::ActionOutcome result;
    bool quiet = false;  // replayed: logged and traced before the crash
    if (journal_ && journal_->replaying()) {
        const journal::ReplayedAction replayed = journal_->replay_action(step_, order.action);
        if (replayed.has_outcome) {
            if (replayed.dropped) return false;
            result.device = replayed.device;
            result.outcome = replayed.outcome;
            quiet = true;
        } else if (!resolve_uncertain(order, result)) {
            return false;
        }
    } else {
        // Journaled (durable) before it is sent; its outcome after.
        if (journal_) journal_->before_action(step_, order);
        result = executor_.execute(order);
        if (journal_) journal_->after_action(step_, order.action, result.outcome);
    }
    note_action(order.action);
    ++domain_actions_;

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
        if (!quiet) {
            log::warn("cycle") << "action " << result.number << " " << order.action << " failed ("
                               << result.device << ")";
            trace_.action(order.action, result.device, result.number, std::string("failed"));
        }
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
            ++exogenous_entries_;
            note_action(text);
            if (quiet) continue;
            log::info("cycle") << "exogenous " << text << " from internal entered the history";
            trace_.exog(text, "internal", now);
        }
        return true;
    }
    if (!order.sensing) {
        prolog::put(next_history, history_with_action);
        if (quiet) return true;
        log::info("cycle") << "action " << result.number << ": " << order.action << " ["
                           << result.device << "]";
        trace_.action(order.action, result.device, result.number, std::nullopt);
        pause_after_action();
        return true;
    }
    term_t translate = PL_new_term_refs(3);
    prolog::put(translate, action);
    prolog::put(translate + 1, value);
    if (!sensing_value_.call(translate)) prolog::put(translate + 2, value);
    std::string reading = text_of(translate + 2);
    if (!quiet) {
        log::info("cycle") << "action " << result.number << ": " << order.action << " -> " << reading
                           << " [" << result.device << "]";
        trace_.action(order.action, result.device, result.number, reading);
    }
    term_t sensed = PL_new_term_refs(4);
    prolog::put(sensed, action);
    prolog::put(sensed + 1, history_with_action);
    prolog::put(sensed + 2, translate + 2);
    if (!handle_sensing_.call(sensed))
        throw PrologError("handle_sensing/4 failed for " + order.action + " = " + reading);
    prolog::put(next_history, sensed + 3);
    if (!quiet) pause_after_action();
    return true;
}

bool Cycle::resolve_uncertain(const em::ActionOrder& order, em::ActionOutcome& result) {
    log::warn("journal") << "action " << order.action << " was sent to " << order.device
                         << " before the crash, and its outcome never journaled";
    std::string resolution;
    bool executed = true;
    Frame frame;
    term_t probe_args = PL_new_term_refs(2);
    term_t has_probe = PL_new_term_ref();
    prolog::parse_term("user:journal_recover/2", has_probe);
    if (order.device == em::InternalDevice::kName) {
        // Nothing left the daemon: doing it again is doing it once.
        resolution = "not executed";
        executed = false;
    } else if (order.sensing) {
        // Sensing asks again: the world's answer now is as good as the lost one.
        resolution = "re-sensed";
        result = executor_.execute(order);
    } else if (current_predicate_.call(has_probe) &&
               (prolog::parse_term(order.action, probe_args), journal_recover_.call(probe_args))) {
        // The domain's probe (a sensing action) tells whether it happened.
        em::ActionOrder probe = order_for(probe_args + 1);
        probe.sensing = true;
        const em::ActionOutcome asked = executor_.execute(probe);
        log::info("journal") << "asked " << probe.action << " on " << asked.device << ": " << asked.outcome;
        if (asked.outcome == "no") {
            resolution = "not executed";
            executed = false;
        } else if (asked.failed()) {
            resolution = "failed";
            result.outcome = "failed";
        } else {
            resolution = "executed";
            result.outcome = "ok";
        }
        result.device = order.device;
    } else {
        resolution = "failed";
        result.device = order.device;
        result.outcome = "failed";
    }
    log::warn("journal") << "uncertain action " << order.action << ": " << resolution;
    trace_.record("uncertain", {{"term", order.action}, {"device", order.device}, {"resolution", resolution}});
    if (executed) journal_->after_action(step_, order.action, result.outcome);
    else journal_->after_action(step_, order.action, "no", true);
    return executed;
}

void Cycle::seed_random_choices() {
    // Seeded per step, not once: a step aborted by an event and computed
    // again chooses the same, and the replay needs no record of the draws.
    // The generator is seeded by the step's first random choice
    // (transfinal's reseed_random/0): seeding is dear, most steps draw nothing.
    Frame frame;
    term_t args = PL_new_term_refs(2);
    if (!PL_put_atom_chars(args, "transfinal_step_seed") ||
        !PL_put_int64(args + 1, static_cast<int64_t>(journal_->seed() + step_)))
        throw PrologError("out of stack");
    nb_setval_.call(args);
}

void Cycle::compact_journal() {
    if (!journal_ || paused_ || halt_requested_ || abort_requested_ || !journal_->compaction_due()) return;
    Frame frame;
    term_t args = PL_new_term_refs(3);
    prolog::put(args, program_);
    prolog::put(args + 1, history_);
    try {
        if (!snapshot_text_.call(args)) throw PrologError("run_snapshot:snapshot_text/3 failed");
    } catch (const PrologError& error) {
        // The run does not depend on it: it goes on, its journal uncompacted.
        journal_->refuse_snapshots(error.what());
        return;
    }
    term_t text = PL_new_term_ref();
    if (!PL_get_arg(1, args + 2, text)) throw PrologError("run_snapshot:snapshot_text/3: no result");
    char* chars = nullptr;
    size_t length = 0;
    if (!PL_get_nchars(text, &length, &chars, CVT_ATOM | CVT_STRING | REP_UTF8)) {
        journal_->refuse_snapshots(text_of(args + 2));
        return;
    }
    std::string state(chars, length);
    if (prolog::functor_name(args + 2) != "ok") {
        journal_->refuse_snapshots(state);
        return;
    }
    journal::RunSnapshot snapshot;
    snapshot.step = step_;
    snapshot.state = std::move(state);
    snapshot.counters = {{"domain_actions", domain_actions_},
                         {"exogenous_entries", exogenous_entries_},
                         {"system_entries", system_entries_},
                         {"system_handled", system_handled_},
                         {"history_length", history_length_.load()}};
    journal_->compact(snapshot);
}

void Cycle::restore_from_snapshot() {
    const journal::RunSnapshot* snapshot = journal_ ? journal_->resumed_snapshot() : nullptr;
    if (!snapshot) return;
    term_t args = PL_new_term_refs(3);
    if (!PL_put_chars(args, PL_STRING | REP_UTF8, snapshot->state.size(), snapshot->state.c_str()))
        throw PrologError("out of stack");
    if (!restore_snapshot_.call(args)) throw PrologError("run_snapshot:restore_snapshot/3 failed");
    prolog::put(program_, args + 1);
    prolog::put(history_, args + 2);
    step_ = snapshot->step;
    const nlohmann::ordered_json& counters = snapshot->counters;
    domain_actions_ = counters.value("domain_actions", 0L);
    exogenous_entries_ = counters.value("exogenous_entries", 0L);
    system_entries_ = counters.value("system_entries", 0L);
    system_handled_ = counters.value("system_handled", 0L);
    history_length_ = counters.value("history_length", 0L);
    log::info("journal") << "restored the snapshot of step " << step_ << " (" << history_length_.load()
                         << " history entries)";
}

void Cycle::pause_after_action() {
    // The legacy layer's set_option(wait_step, N) keeps the pause in this
    // flag, in seconds (0.0 for none): read without a query. No flag, no
    // legacy option set: no pause.
    static const atom_t flag = PL_new_atom("indigologd_wait_step");
    double seconds = 0;
    if (!PL_current_prolog_flag(flag, PL_FLOAT, &seconds)) return;
    if (seconds <= 0) return;
    log::debug("cycle") << "wait_step: pausing " << seconds << " s";
    // In slices, so that a stop request is not kept waiting.
    using Clock = std::chrono::steady_clock;
    const Clock::time_point deadline =
        Clock::now() + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(seconds));
    const Clock::duration slice = std::chrono::milliseconds(50);
    while (!stop_requested()) {
        const Clock::time_point now = Clock::now();
        if (now >= deadline) break;
        std::this_thread::sleep_for(std::min(slice, deadline - now));
    }
}

void Cycle::note_interrupt() {
    // Its record is written when the event that caused it enters the history.
    interrupted_at_ = std::chrono::steady_clock::now();
    interrupt_to_record_ = true;
    log::debug("cycle") << "step interrupted";
    if (interrupt_.resent() != interrupts_resent_) {
        interrupts_resent_ = interrupt_.resent();
        log::warn("cycle") << "the step left on its interrupt only when it was sent again (Prolog code had "
                              "swallowed it); " << interrupts_resent_ << " sent again so far";
    }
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
                                {"signal_after_us", us(cause.received, interrupt_.last_thrown())},
                                {"in_history_after_us", us(cause.received, std::chrono::steady_clock::now())}});
}

void Cycle::wait_for_exogenous_event() {
    // Idle time: a good moment for an optional roll forward.
    if (!roll_forward(can_roll_)) return;  // stopped: the next iterate ends the run
    // Replayed: the journal has what ended the wait (nothing, when it
    // ended without an event: a halt, a stop).
    if (journal_ && journal_->replaying()) {
        if (absorb_exogenous_events() || journal_->replaying()) return;
    }
    if (queue_.size() == 0) {
        log::info("cycle") << "waiting for an exogenous action";
        if (!can_be_woken_)
            log::warn("cycle") << "nothing can send an exogenous action (no --exog-port, no device that "
                                  "reports events): this wait lasts until SIGINT or SIGTERM";
    }
    waiting_ = true;
    publish_to_inspector(true);
    // A debug request is served without ending the wait: only an event that
    // enters the history (or halt, abort, a stop) does.
    for (;;) {
        queue_.wait_for_event([this] { return stop_requested(); });
        if (stop_requested() || absorb_exogenous_events() || halt_requested_ || abort_requested_) break;
    }
    waiting_ = false;
}

void Cycle::hold_while_paused() {
    if (!paused_) return;
    if (!pause_logged_) {
        // Here the pause takes effect: no step is computed until resume.
        log::info("cycle") << "paused after " << history_length_.load() << " history entries";
        trace_.record("pause", {{"term", "pause"}, {"history_length", history_length_.load()}});
    }
    pause_logged_ = true;
    publish_to_inspector(true);
    // Returns also for a request (halt, abort, debug), obeyed paused or not.
    queue_.wait_while([this] { return paused_.load() && !stop_requested(); });
    if (!paused_ && !stop_requested()) {
        log::info("cycle") << "resumed";
        trace_.record("resume", {{"term", "resume"}, {"history_length", history_length_.load()}});
        pause_logged_ = false;
    }
}

void Cycle::snapshot(term_t history) {
    Frame frame;
    std::string program = text_of(program_);
    std::string past = text_of(history);
    log::info("debug") << "program: " << program;
    log::info("debug") << "history: " << past;
    // Fluent text -> value text: {"loc":"kitchen"} (FluentReader, shared
    // with the inspector).
    nlohmann::ordered_json fluents = nlohmann::ordered_json::object();
    try {
        fluents = fluent_reader_.read(history, [](const std::string& name, const std::string& reading) {
            log::info("debug") << "  " << name << " = " << reading;
        });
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
    journal_control("pause");
    paused_ = true;
    queue_.notify();
}

void Cycle::resume() {
    journal_control("resume");
    paused_ = false;
    queue_.notify();
}

void Cycle::step_once() {
    journal_control("step");
    single_step_ = true;
    paused_ = false;
    queue_.notify();
}

void Cycle::journal_control(const char* term) {
    if (!journal_) return;
    try {
        journal_->control(term);
    } catch (const std::exception& error) {
        // The request is obeyed all the same; only a crash would forget it.
        log::error("journal") << term << ": " << error.what();
    }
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
