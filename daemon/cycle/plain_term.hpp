#pragma once
// The Prolog term of a plain line (PlainTermLine), built with the foreign
// interface instead of Prolog's reader: a few microseconds against the
// reader's tens (a string stream, positions, the variable scan). Used for
// every port event twice on its way to the agent: the port's check and the
// cycle's history entry.
#include "cycle/plain_term_line.hpp"

#include <SWI-Prolog.h>

namespace indigologd::cycle {

// Unifies `out` (an unbound term reference) with the term `plain` reads as.
// False only when Prolog is out of stack; `out` may then be partly bound.
bool put_plain_term(const PlainTermLine& plain, term_t out);

}  // namespace indigologd::cycle
