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
        request,      // `text` is a request to the daemon from the port: halt, abort, debug
    };
    Kind kind = Kind::action;
    std::string text;    // term text, writeq style
    std::string source;  // "port", a device name, or "internal"
    std::chrono::system_clock::time_point arrived = std::chrono::system_clock::now();
    std::chrono::steady_clock::time_point received = std::chrono::steady_clock::now();
    // Set by the sink when the event is queued (checked, translated): what
    // happened before it is the reader's part of the interrupt latency.
    std::chrono::steady_clock::time_point queued{};
    // The seq of its record in the write-ahead journal (--journal), 0 when
    // it has none: the cycle tells the journal which accepted event entered
    // the history.
    long journal_id = 0;
};

class ExogSink {
public:
    virtual ~ExogSink() = default;
    // Thread-safe; never blocks for long; keeps arrival order. Only an event
    // already checked is pushed: a push may abort the step being computed.
    virtual void push(ExogEvent event) = 0;

    // push() for a producer that answers for the event (the port says `ok`
    // only when this returns true): false when the sink takes no more
    // events because the run has ended. An event taken is never lost.
    virtual bool offer(ExogEvent event) {
        push(std::move(event));
        return true;
    }
    // True once the run has ended: nothing is taken any more.
    virtual bool closed() const { return false; }
};

}  // namespace indigologd::em
