#pragma once
// The top-level sense-think-act cycle (manual §3.1, docs/cycle.md):
// roll forward when the projector must, put pending exogenous events into
// the history, compute one step (final / trans / failed / interrupted) and
// act on it. Prolog computes; this class decides what happens next.
#include <SWI-Prolog.h>

#include <atomic>
#include <chrono>
#include <deque>
#include <functional>
#include <mutex>
#include <string>
#include <unordered_map>
#include <vector>

#include "cycle/cycle_control.hpp"
#include "cycle/exog_queue.hpp"
#include "cycle/fluent_reader.hpp"
#include "cycle/inspector_feed.hpp"
#include "cycle/long_step_watch.hpp"
#include "cycle/run_status.hpp"
#include "em/action_executor.hpp"
#include "prolog/predicate.hpp"
#include "prolog/plain_term_writer.hpp"
#include "prolog/step_interrupt.hpp"
#include "trace/trace_writer.hpp"

namespace indigologd::journal {
class CycleJournal;
}

namespace indigologd::cycle {

struct CycleOptions {
    std::string controller;  // --controller: asserts controller(X), picks control(X)
    std::string program;     // --program: run this program instead of main
};

class Cycle : public CycleControl {
public:
    // Construct and run on the thread that owns the Prolog engine.
    Cycle(em::ActionExecutor& executor, trace::TraceWriter& trace, ExogQueue& queue);

    // Runs the application's program to its end. Throws PrologError when
    // the program cannot be started (no main, bad --program).
    RunStatus run(const CycleOptions& options);

    // Runs when the program has ended, before the trace's `end` record (the
    // daemon stops its devices there, so that their last records come first).
    void on_finished(std::function<void()> hook) { on_finished_ = std::move(hook); }

    // Any thread (e.g. on SIGTERM): end the run cleanly as soon as possible,
    // aborting the step being computed.
    void request_stop();

    // Whether anything can send an exogenous event (the port, a device
    // process): when nothing can, a wait is said to be endless (a warning).
    void set_can_be_woken(bool can) { can_be_woken_ = can; }

    // --journal (docs/journal.md): what happens is journaled, and a resumed
    // journal is replayed first. Before run().
    void set_journal(journal::CycleJournal* journal) { journal_ = journal; }
    // The inspector (--http-port) gets a snapshot after each step; none without.
    void set_inspector_feed(InspectorFeed* feed) { feed_ = feed; }

    void pause() override;
    void resume() override;
    void step_once() override;
    CycleStatus status() const override;
    void release_held_action() override { executor_.cancel_pending(); }

private:
    enum class StepKind { final, trans, failed, interrupted };

    bool iterate(RunStatus& status);
    // False when a stop request aborted the roll (the run is to end).
    bool roll_forward(const prolog::Predicate& condition);
    // Pending events into the history (a debug request is served instead);
    // true when something entered the history.
    bool absorb_exogenous_events();
    // from_journal: replayed events, already journaled, neither logged nor traced again.
    bool absorb(std::vector<em::ExogEvent> events, bool from_journal = false);
    void absorb_accepted_at_end();
    // The program (or what it will become) has the system interrupts of
    // prioritized_interrupts/1, so it obeys halt, abort and debug itself.
    static bool has_system_interrupts(term_t program);
    StepKind compute_step(term_t next_program, term_t next_history);
    bool act(term_t next_program, term_t next_history);
    // False when the action turned out not executed after a crash (--resume):
    // the step did not happen.
    bool execute_domain_action(term_t action, term_t history_with_action, term_t next_history);
    em::ActionOrder order_for(term_t action);
    void decide_routing();
    // The step's final/trans query; no interrupt bookkeeping.
    StepKind query_step(term_t next_program, term_t next_history);
    // --resume: the action was sent before the crash, its outcome never
    // journaled (docs/journal.md). False: it was not executed.
    bool resolve_uncertain(const em::ActionOrder& order, em::ActionOutcome& result);
    void seed_random_choices();
    // --journal: between steps, hands the journal a snapshot when one is due;
    // --resume: starts from the journal's snapshot (docs/journal.md).
    void compact_journal();
    void journal_control(const char* term);  // a pause or its end, journaled (any thread)
    void restore_from_snapshot();
    // as_given: the --program text when there is one; else proc(main, _).
    void start_main_program(bool as_given);
    void note_interrupt();
    void record_interrupt(const em::ExogEvent& cause, const std::string& text);
    void wait_for_exogenous_event();
    // The legacy option wait_step (seconds to pause after each executed
    // domain action, set_option(wait_step, N)), read after every action
    // from the flag the legacy layer keeps.
    void pause_after_action();
    void hold_while_paused();
    void snapshot(term_t history);
    // idle: the cycle is about to wait (for an event, in a pause): always published.
    void publish_to_inspector(bool idle = false) {
        if (feed_) feed_->publish(program_, history_, history_length_.load(), idle);
    }
    void drop_from_history(term_t history, const char* request, term_t out);
    void note_action(const std::string& text, long count = 1);
    bool stop_requested() const { return stop_.load(); }

    em::ActionExecutor& executor_;
    trace::TraceWriter& trace_;
    ExogQueue& queue_;
    prolog::StepInterrupt interrupt_;
    prolog::PlainTermWriter action_writer_;  // the actions' texts (order_for)
    std::uint64_t interrupts_resent_ = 0;  // interrupt_.resent() when last logged
    CycleOptions options_;
    std::function<void()> on_finished_;
    InspectorFeed* feed_ = nullptr;
    std::atomic<bool> single_step_{false};  // pause after the next step

    term_t program_ = 0;  // live between steps, never copied: see iterate()
    term_t history_ = 0;

    std::atomic<bool> stop_{false};
    std::atomic<bool> paused_{false};
    std::atomic<bool> waiting_{false};
    std::chrono::steady_clock::time_point interrupted_at_{};
    bool interrupt_to_record_ = false;
    bool halt_requested_ = false;   // by the port: the run ends `halted` before the next step
    bool abort_requested_ = false;  // by the port: the program becomes ?(false)
    bool pause_logged_ = false;
    std::atomic<long> history_length_{0};
    // What the history holds, for the last log line: domain actions
    // executed, exogenous events, system actions kept in it
    // (stop_interrupts, ...); and the system actions handled outside it
    // (wait, debug_exec, ...).
    long domain_actions_ = 0;
    long exogenous_entries_ = 0;
    long system_entries_ = 0;
    long system_handled_ = 0;
    bool can_be_woken_ = true;
    LongStepWatch step_watch_;
    mutable std::mutex recent_mutex_;
    std::deque<std::string> recent_actions_;
    journal::CycleJournal* journal_ = nullptr;
    long step_ = 0;  // transitions made since the run's start: the journal's clock
    bool replay_end_seen_ = false;

    const prolog::Predicate next_step_{"transfinal", "next_step", 5};
    const prolog::Predicate initialize_db_{"projector", "initializeDB", 0};
    const prolog::Predicate finalize_db_{"projector", "finalizeDB", 0};
    const prolog::Predicate must_roll_{"projector", "must_roll", 1};
    const prolog::Predicate can_roll_{"projector", "can_roll", 1};
    const prolog::Predicate roll_db_{"projector", "roll_db", 2};
    const prolog::Predicate handle_sensing_{"projector", "handle_sensing", 4};
    const prolog::Predicate sensing_{"projector", "sensing", 2};
    const prolog::Predicate system_action_{"projector", "system_action", 1};
    // A system action's name the application declares as its own action
    // (the vanilla interpreters' stop_interrupts): executed, not handled.
    const prolog::Predicate application_action_{"transfinal", "application_action", 1};
    const FluentReader fluent_reader_;
    const prolog::Predicate main_program_{"indigologd", "main_program", 3};
    const prolog::Predicate history_without_{"indigologd", "history_without", 3};
    const prolog::Predicate action_route_{"execution_info", "action_route", 3};
    // Decided when the run starts (decide_routing): routed by name and
    // arity alone, an action's device is asked of Prolog once per name; a
    // domain that declares no sensing has no sensing action to ask about.
    const prolog::Predicate routes_by_name_query_{"execution_info", "routes_by_name", 0};
    const prolog::Predicate may_sense_query_{"projector", "may_sense", 0};
    bool routes_by_name_ = false;
    bool may_sense_ = true;
    std::unordered_map<functor_t, std::string> device_by_name_;
    const prolog::Predicate sensing_value_{"execution_info", "sensing_value", 3};
    const prolog::Predicate exog_from_code_{"execution_info", "exog_from_code", 2};
    const prolog::Predicate nb_setval_{"system", "nb_setval", 2};
    const prolog::Predicate current_predicate_{"system", "current_predicate", 1};
    const prolog::Predicate journal_recover_{"user", "journal_recover", 2};
    const prolog::Predicate snapshot_text_{"run_snapshot", "snapshot_text", 3};
    const prolog::Predicate restore_snapshot_{"run_snapshot", "restore_snapshot", 3};
};

}  // namespace indigologd::cycle
