#pragma once
// What the inspector asks of the daemon besides what the cycle publishes:
// the live status (read without stopping the cycle), exogenous events and
// control requests. The daemon's implementation (cycle/inspector_bridge)
// answers events exactly as the exogenous port does. Called on the HTTP
// server's thread only.
#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace indigologd::inspector {

struct LiveStatus {
    long history_length = 0;
    std::size_t pending_events = 0;
    bool computing_step = false;
    bool paused = false;
    bool waiting = false;
    std::vector<std::string> last_actions;  // most recent first
};

class InspectorBackend {
public:
    virtual ~InspectorBackend() = default;
    virtual LiveStatus live() const = 0;
    // One line as the exogenous port reads it; the port's reply line
    // ("ok TERM" / "error REASON").
    virtual std::string exog(std::string_view line) = 0;
    // pause, resume, step (one step, then pause), halt; "ok ..." / "error ...".
    virtual std::string control(std::string_view command) = 0;
};

}  // namespace indigologd::inspector
