#pragma once
// Where exogenous events go. The EM (device connections, the exogenous port)
// pushes into a sink it is given; the cycle owns the queue behind it and the
// interrupt the push may trigger. Nothing in em/ knows the cycle.
#include <chrono>
#include <string>

namespace indigologd::em {

struct ExogEvent {
    enum class Kind {
        action,       // `text` is an exogenous action already checked (exog port)
        device_code,  // `text` is a device's low-level code, to translate
    };
    Kind kind = Kind::action;
    std::string text;    // term text, writeq style
    std::string source;  // "port", a device name, or "internal"
    std::chrono::system_clock::time_point arrived = std::chrono::system_clock::now();
    std::chrono::steady_clock::time_point received = std::chrono::steady_clock::now();
    // Set by the sink when the event is queued (checked, translated): what
    // happened before it is the reader's part of the interrupt latency.
    std::chrono::steady_clock::time_point queued{};
};

class ExogSink {
public:
    virtual ~ExogSink() = default;
    // Thread-safe; never blocks for long; keeps arrival order.
    virtual void push(ExogEvent event) = 0;

    // A line that may be an event has arrived and is being checked: the sink
    // may start aborting the step being computed now, so that leaving it
    // overlaps the check. Each announce() is followed by one settle(), after
    // the event was pushed or rejected.
    virtual void announce() {}
    virtual void settle() {}
};

}  // namespace indigologd::em
