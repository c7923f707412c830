#pragma once
// The one queue of exogenous events (the port, devices, the internal device),
// in arrival order. A push while a step is being computed interrupts it:
// only checked events and the port's requests are pushed, so a line that is
// refused never costs the agent a step.
#include <condition_variable>
#include <deque>
#include <functional>
#include <mutex>
#include <optional>
#include <vector>

#include "em/exog_sink.hpp"
#include "prolog/step_interrupt.hpp"

namespace indigologd::cycle {

class ExogQueue : public em::ExogSink {
public:
    // Dropped (with a log line) once the queue is closed.
    void push(em::ExogEvent event) override;
    // False once closed. A request (halt, abort, debug) already pending is
    // not queued again: the duplicate is answered but costs nothing.
    bool offer(em::ExogEvent event) override;
    bool closed() const override;

    // Cycle thread: all pending events, oldest first.
    std::vector<em::ExogEvent> take_all();
    std::size_t size() const;
    // When the oldest pending event was received, and its text (for the
    // interrupt's latency); nullopt when nothing is pending.
    std::optional<em::ExogEvent> oldest() const;

    // Cycle thread, at the end of the run: takes no more events from now on
    // and returns the ones still pending (they were accepted: they go into
    // the history before the end).
    std::vector<em::ExogEvent> close();

    // Starts an interruptible step unless events are already waiting (then
    // false: absorb them first). Together with push() under one lock, no
    // event can slip in between "nothing pending" and "step running".
    bool begin_step(prolog::StepInterrupt& interrupt);
    void end_step(prolog::StepInterrupt& interrupt);
    // A computation only a stop request may abort (a roll forward, which
    // an event must not cut in half): notify(true) raises `interrupt`,
    // push() does not.
    void begin_stoppable(prolog::StepInterrupt& interrupt);
    void end_stoppable(prolog::StepInterrupt& interrupt);

    // Blocks until an event is pending or `stop()` is true (re-checked on notify()).
    void wait_for_event(const std::function<bool()>& stop);
    // Blocks while `hold()` is true and no request is pending (a request is
    // obeyed paused or not).
    void wait_while(const std::function<bool()>& hold);
    // Wakes every waiter so it re-checks its condition, and aborts the step
    // being computed when `abort_step` (a stop request, say).
    void notify(bool abort_step = false);

private:
    mutable std::mutex mutex_;
    std::condition_variable changed_;
    std::deque<em::ExogEvent> events_;
    prolog::StepInterrupt* running_step_ = nullptr;
    prolog::StepInterrupt* stoppable_ = nullptr;
    int requests_ = 0;  // requests among events_
    bool closed_ = false;
};

}  // namespace indigologd::cycle
