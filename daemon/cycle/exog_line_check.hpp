#pragma once
// The check every line from outside takes before it can become an event (the
// exogenous port, the inspector's POST /api/exog, an MQTT payload):
// prolog/em/exog_port.pl reads it as data, within the limits, and decides it
// against the domain's exog_action/1 and the run's new-name budget.
#include <cstddef>
#include <memory>
#include <string>
#include <string_view>

namespace indigologd::cycle {

class ExogLineCheck {
public:
    struct Decision {
        std::string kind;  // "action", "system" or "error"
        std::string text;  // the event's text, the request's name or why not
    };

    // Prolog must be initialised before the first decision. The thread that
    // calls gets a Prolog engine of its own; exog_port.pl is loaded from
    // `prolog_dir` at the first call. One thread at a time.
    ExogLineCheck(std::string prolog_dir, std::size_t max_term_chars, std::size_t max_term_depth);
    ~ExogLineCheck();

    // Loads what the decisions need now (throws PrologError).
    void prepare();
    Decision decide(std::string_view line);

private:
    std::string prolog_dir_;
    std::size_t max_term_chars_;
    std::size_t max_term_depth_;
    struct Prolog;  // looked up on the calling thread, once its engine exists
    std::unique_ptr<Prolog> prolog_;
};

}  // namespace indigologd::cycle
