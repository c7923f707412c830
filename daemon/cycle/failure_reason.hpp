#pragma once
// Why a run failed (prolog/check/why_failed.pl): the first blocked element
// of the remaining program, as its author wrote it, and the cause.
#include <SWI-Prolog.h>

#include <string>

namespace indigologd::cycle {

// The reason configuration (program, history), which has no transition and
// is not final, cannot go on. Never throws: when the explanation itself
// fails, says so.
std::string failure_reason(term_t program, term_t history);

// The reason of a runtime fault: its message; when the fault is a name
// Prolog does not know (an unknown procedure or program term met while
// stepping), also the blocked element and why, as for a failed run.
std::string fault_reason(const std::string& message, term_t program, term_t history);

}  // namespace indigologd::cycle
