#pragma once
#include <SWI-Prolog.h>

#include <string>
#include <string_view>

namespace indigologd::prolog {

// The term as Prolog text: writeq style when quoted, print style otherwise.
// Callable on any thread with an engine, in or out of a foreign predicate:
// the text is copied out and Prolog's buffer released before returning.
std::string text_of(term_t term, bool quoted = true);

// The text of an atom or a string as it is (no quotes); other terms as
// text_of(term, false). Same buffer discipline as text_of.
std::string atomic_text(term_t term);

// Reads `text` as one term into `out` (data: nothing is called). Throws
// PrologError with the syntax error's message when it is not a term.
void parse_term(std::string_view text, term_t out);

// The name of an atom, or of a compound's functor ("" for other terms).
std::string functor_name(term_t term, int* arity = nullptr);

}  // namespace indigologd::prolog

namespace indigologd::prolog {

// PL_put_term / PL_cons_list that cannot be ignored: they fail only when the
// engine is out of stack, which is a runtime fault.
void put(term_t to, term_t from);
void cons(term_t list, term_t head, term_t tail);

}  // namespace indigologd::prolog
