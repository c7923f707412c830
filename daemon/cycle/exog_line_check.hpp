#pragma once
// The check every line from outside takes before it can become an event (the
// exogenous port, the inspector's POST /api/exog, an MQTT payload):
// prolog/em/exog_port.pl reads it as data, within the limits, and decides it
// against the domain's exog_action/1 and the run's new-name budget.
#include <cstddef>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <unordered_set>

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
    // The full check in Prolog alone (what decide() does for any line that
    // is not plain; the tests compare both).
    Decision decide_in_prolog(std::string_view line);
    // How many decisions were made without the reader.
    std::size_t plain_decisions() const { return plain_decisions_; }

private:
    // A plain line (plain_term_line.hpp) decided without the reader, or
    // nothing when the full check is to decide: an error, a functor not
    // made yet (the new-name budget is the full check's), an operator.
    std::optional<Decision> decide_plain(std::string_view line);
    bool functor_exists(std::string_view name, std::size_t arity);

    std::string prolog_dir_;
    std::size_t max_term_chars_;
    std::size_t max_term_depth_;
    struct Prolog;  // looked up on the calling thread, once its engine exists
    std::unique_ptr<Prolog> prolog_;
    // Functors known to exist: SWI-Prolog never frees one once made.
    std::unordered_set<std::string> made_functors_;
    std::size_t plain_decisions_ = 0;
};

}  // namespace indigologd::cycle
