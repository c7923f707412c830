#pragma once
// The one door through which the cycle has actions executed in the world.
// The cycle resolves *where* and *as what* an action runs (how_to_execute/3,
// in Prolog) and hands the result here as plain text; whoever implements this
// (the internal device, the environment manager) never touches Prolog terms.
#include <string>

namespace indigologd::em {

struct ActionOrder {
    std::string device;  // device name; InternalDevice::kName when none matched
    std::string action;  // the high-level action, writeq text (logs, scripts)
    std::string code;    // the low-level code sent to the device, writeq text
    bool sensing = false;
};

struct ActionOutcome {
    long number = 0;          // the EM's action number (1, 2, ...)
    std::string device;       // who executed it
    std::string outcome;      // term text; "failed" when the action failed
    bool failed() const { return outcome == "failed"; }
};

class ActionExecutor {
public:
    virtual ~ActionExecutor() = default;
    // Blocks until the action's outcome is known (or it failed).
    virtual ActionOutcome execute(const ActionOrder& order) = 0;

    // The run is ending: an execute() waiting for an outcome returns now
    // with `failed`, and later ones fail at once. Any thread.
    virtual void cancel_pending() {}
};

}  // namespace indigologd::em
