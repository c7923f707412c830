#include "prolog/terms.hpp"

#include "prolog/predicate.hpp"
#include "prolog/prolog_error.hpp"

namespace indigologd::prolog {

std::string text_of(term_t term, bool quoted) {
    // BUF_STACK strings are freed only when a foreign predicate returns or
    // their mark is released. The cycle and the port's thread call this
    // outside any foreign predicate, millions of times in a long run:
    // without the mark every text stays allocated until Prolog aborts with
    // "Too many stacked strings" (about 2^20 of them).
    std::string text;
    bool printed = false;
    PL_STRINGS_MARK();
    char* chars = nullptr;
    size_t length = 0;
    unsigned flags = (quoted ? CVT_WRITEQ : CVT_WRITE) | BUF_STACK | REP_UTF8;
    if (PL_get_nchars(term, &length, &chars, flags)) {
        text.assign(chars, length);
        printed = true;
    }
    PL_STRINGS_RELEASE();
    if (printed) return text;
    PL_clear_exception();
    return "<unprintable term>";
}

std::string atomic_text(term_t term) {
    std::string text;
    bool found = false;
    PL_STRINGS_MARK();  // as in text_of: no string outlives this call
    char* chars = nullptr;
    size_t length = 0;
    if (PL_get_nchars(term, &length, &chars, CVT_ATOM | CVT_STRING | BUF_STACK | REP_UTF8)) {
        text.assign(chars, length);
        found = true;
    }
    PL_STRINGS_RELEASE();
    if (found) return text;
    PL_clear_exception();
    return text_of(term, false);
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
