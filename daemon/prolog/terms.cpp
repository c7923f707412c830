#include "prolog/terms.hpp"

#include "prolog/predicate.hpp"
#include "prolog/prolog_error.hpp"

namespace indigologd::prolog {

std::string text_of(term_t term, bool quoted) {
    char* chars = nullptr;
    size_t length = 0;
    unsigned flags = (quoted ? CVT_WRITEQ : CVT_WRITE) | BUF_STACK | REP_UTF8;
    if (!PL_get_nchars(term, &length, &chars, flags)) {
        PL_clear_exception();
        return "<unprintable term>";
    }
    return std::string(chars, length);
}

void parse_term(std::string_view text, term_t out) {
    std::string source(text);
    if (!PL_chars_to_term(source.c_str(), out)) {
        // On a syntax error PL_chars_to_term leaves the error term in `out`.
        std::string message = exception_message(out);
        PL_clear_exception();
        throw PrologError(message);
    }
}

std::string functor_name(term_t term, int* arity) {
    atom_t name;
    size_t n = 0;
    if (PL_get_name_arity(term, &name, &n)) {
        if (arity) *arity = static_cast<int>(n);
        return PL_atom_chars(name);
    }
    if (arity) *arity = -1;
    return "";
}

}  // namespace indigologd::prolog

namespace indigologd::prolog {

void put(term_t to, term_t from) {
    if (!PL_put_term(to, from)) throw PrologError("Prolog is out of stack");
}

void cons(term_t list, term_t head, term_t tail) {
    if (!PL_cons_list(list, head, tail)) throw PrologError("Prolog is out of stack");
}

}  // namespace indigologd::prolog
