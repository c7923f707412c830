#pragma once
// What the exogenous port (and anything else outside the cycle) may ask of
// the running cycle besides queueing events.
#include <cstddef>
#include <string>
#include <vector>

namespace indigologd::cycle {

struct CycleStatus {
    long history_length = 0;                 // actions in the history, rolled ones included
    std::vector<std::string> last_actions;   // most recent first
    std::size_t pending_events = 0;          // queued, not yet in the history
    bool computing_step = false;             // a trans/final step is being computed
    bool paused = false;
    bool waiting = false;                    // blocked in `wait` for an exogenous action
};

class CycleControl {
public:
    virtual ~CycleControl() = default;
    virtual void pause() = 0;    // before the next step (the daemon's break_exec)
    virtual void resume() = 0;
    // One step, then a pause (the inspector's `step`): resumes if paused.
    virtual void step_once() { resume(); }
    virtual CycleStatus status() const = 0;
    // A halt is on its way to the cycle: an action a device holds must not
    // keep it waiting (the action is recorded as not done).
    virtual void release_held_action() {}
};

}  // namespace indigologd::cycle
