#include "cycle/failure_reason.hpp"

#include "cycle/app_check.hpp"
#include "log/log.hpp"
#include "prolog/frame.hpp"
#include "prolog/predicate.hpp"
#include "prolog/prolog_error.hpp"
#include "prolog/terms.hpp"

namespace indigologd::cycle {

std::string failure_reason(term_t program, term_t history) {
    try {
        ensure_checks_loaded();
        prolog::Frame frame;
        static const prolog::Predicate explain("why_failed", "explain_failure", 3);
        term_t args = PL_new_term_refs(3);
        prolog::put(args, program);
        prolog::put(args + 1, history);
        if (!explain.call(args)) return "no explanation found";
        return prolog::text_of(args + 2, false);
    } catch (const std::exception& error) {
        return std::string("no explanation: ") + error.what();
    }
}

std::string fault_reason(const std::string& message, term_t program, term_t history) {
    // Prolog's texts for existence errors: "Unknown procedure: ...",
    // "program `T' does not exist".
    if (message.find("Unknown") == std::string::npos && message.find("does not exist") == std::string::npos)
        return message;
    const std::string why = failure_reason(program, history);
    log::error("cycle") << "where: " << why;
    return message + " (" + why + ")";
}

}  // namespace indigologd::cycle
