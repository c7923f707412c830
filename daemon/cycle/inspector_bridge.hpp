#pragma once
// The daemon's side of the inspector's backend: events posted to /api/exog
// take exactly the path of a port line (exog_line_text, then an
// ExogPortHandler: the same checks, the same queue, the same reply), and
// pause, resume and halt are the port's requests; `step` asks the cycle for
// one step and a pause after it. Runs on the inspector's HTTP thread, which
// gets a Prolog engine of its own through its handler.
#include "cycle/cycle_control.hpp"
#include "cycle/exog_port_handler.hpp"
#include "em/exog_sink.hpp"
#include "inspector/inspector_backend.hpp"

namespace indigologd::cycle {

class InspectorBridge : public inspector::InspectorBackend {
public:
    // `handler` is the inspector's own (one handler per calling thread).
    InspectorBridge(ExogPortHandler& handler, CycleControl& control, const em::ExogSink& queue)
        : handler_(handler), control_(control), queue_(queue) {}

    inspector::LiveStatus live() const override;
    std::string exog(std::string_view line) override;
    std::string control(std::string_view command) override;

private:
    ExogPortHandler& handler_;
    CycleControl& control_;
    const em::ExogSink& queue_;  // closed: the run has ended
};

}  // namespace indigologd::cycle
