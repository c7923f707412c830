#include "cycle/inspector_bridge.hpp"

#include <chrono>

#include "exog/exog_line_text.hpp"
#include "log/log.hpp"

namespace indigologd::cycle {

inspector::LiveStatus InspectorBridge::live() const {
    const CycleStatus status = control_.status();
    inspector::LiveStatus live;
    live.history_length = status.history_length;
    live.pending_events = status.pending_events;
    live.computing_step = status.computing_step;
    live.paused = status.paused;
    live.waiting = status.waiting;
    live.last_actions = status.last_actions;
    return live;
}

std::string InspectorBridge::exog(std::string_view line) {
    const auto received = std::chrono::steady_clock::now();
    // As ExogSession does with a complete line.
    const exog::ExogLineText text = exog::exog_line_text(line);
    if (!text.ok) {
        log::warn("inspector") << text.error << ": " << exog::line_excerpt(line);
        return "error " + text.error;
    }
    try {
        return handler_.handle_line(text.text, received);
    } catch (const std::exception& e) {
        log::error("inspector") << "event " << exog::line_excerpt(line) << ": " << e.what();
        return std::string("error internal: ") + e.what();
    }
}

std::string InspectorBridge::control(std::string_view command) {
    if (command == "step") {
        if (queue_.closed()) return "error the run has ended";
        control_.step_once();
        log::info("inspector") << "one step requested by the inspector";
        return "ok step";
    }
    // pause, resume, halt: the port's requests, answered as the port does.
    return exog(command);
}

}  // namespace indigologd::cycle
