#pragma once
// What a line of the exogenous port means, as the daemon decides it: the line
// is read by prolog/em/exog_port.pl as data and checked against the domain's
// exog_action/1. Only then is it handed on: accepted actions and the requests
// halt/abort/debug go into the exogenous queue (the cycle obeys the requests
// whatever the program); pause/resume/status are asked of the cycle directly.
// Once the run has ended every line is answered `error the run has ended`.
#include "cycle/cycle_control.hpp"
#include "cycle/exog_line_check.hpp"
#include "exog/exog_line_handler.hpp"
#include "em/exog_sink.hpp"

#include <memory>
#include <string>
#include <string_view>

namespace indigologd::cycle {

class ExogPortHandler : public exog::ExogLineHandler {
public:
    struct Limits {
        std::size_t max_term_chars = 64 * 1024;  // exog_port.pl max_length
        std::size_t max_term_depth = 256;        // exog_port.pl max_depth
    };

    // Prolog must be initialised before the first line. The handler gives the
    // thread that calls it (the server's) a Prolog engine of its own, and
    // loads exog_port.pl from `prolog_dir` if it is not loaded yet. Called by
    // one thread at a time (ExogServer has one).
    ExogPortHandler(em::ExogSink& sink, CycleControl& control, std::string prolog_dir);
    ExogPortHandler(em::ExogSink& sink, CycleControl& control, std::string prolog_dir,
                    Limits limits);
    ~ExogPortHandler() override;

    std::string handle_line(std::string_view line,
                            std::chrono::steady_clock::time_point received) override;

private:
    std::string system_request(const std::string& name,
                               std::chrono::steady_clock::time_point received);
    // false: the run has ended, the event was not taken.
    bool offer(em::ExogEvent::Kind kind, const std::string& text,
               std::chrono::steady_clock::time_point received);
    std::string status_reply() const;

    em::ExogSink& sink_;
    CycleControl& control_;
    Limits limits_;
    ExogLineCheck check_;
};

}  // namespace indigologd::cycle
