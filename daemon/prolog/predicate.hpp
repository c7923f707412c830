#pragma once
#include <SWI-Prolog.h>

#include <string>

namespace indigologd::prolog {

// A predicate looked up once (module:name/arity) and called many times.
class Predicate {
public:
    Predicate(const char* module, const char* name, int arity);
    int arity() const { return arity_; }
    const std::string& name() const { return label_; }

    // Calls the predicate with arguments args..args+arity-1 (from
    // PL_new_term_refs). true: it succeeded, its bindings are kept (first
    // solution); false: it failed. A Prolog exception becomes PrologError,
    // and the engine's exception is cleared.
    bool call(term_t args) const;

private:
    predicate_t handle_;
    int arity_;
    std::string label_;
};

// The text Prolog would print for an exception term (message_to_codes).
std::string exception_message(term_t exception);

}  // namespace indigologd::prolog
