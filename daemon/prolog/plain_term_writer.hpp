#pragma once
#include <SWI-Prolog.h>

#include <string>
#include <unordered_map>

#include "prolog/predicate.hpp"

namespace indigologd::prolog {

// The characters of a name writeq/1 writes unquoted (when it is no
// operator): a lowercase ASCII letter first, then letters, digits, `_`.
// The port's plain-line reader (cycle/plain_term_line.cpp) reads names by
// the same rule.
inline bool name_start_char(char c) { return c >= 'a' && c <= 'z'; }
inline bool name_char(char c) {
    return name_start_char(c) || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_';
}

// The writeq/1 text of the terms most actions are — `inc(3)`, `pong(12)`,
// `goto(kitchen, 2)`, `tick` — written here without Prolog's writer, which
// costs ~5k instructions a term (the dearest part of routing an action).
// A term is plain when it is made of integers and of names (atoms and
// compound functors) that writeq/1 writes as they are: a lowercase ASCII
// letter, then letters, digits and `_`, and no operator of that name in
// `user`. Anything else (quotes, operators, lists, strings, floats,
// variables, deeper than 64) is left to Prolog's writer: text() gives the
// same text as text_of(term) for every term.
//
// Whether a name is plain is asked of Prolog once per name and kept (the
// atom is registered, so that it is never collected and its handle never
// stands for another name). An operator defined with op/3 after a name was
// first written is not seen: applications define theirs while loading.
// One writer per thread (it keeps no lock).
class PlainTermWriter {
public:
    // The writeq/1 text of `term`.
    std::string text(term_t term);

    // Appends the text of `term` to `out` and returns true when the term is
    // plain; returns false otherwise (`out` may then hold part of it).
    bool write(term_t term, std::string& out);

    std::size_t names_known() const { return plain_names_.size(); }

private:
    bool write_term(term_t term, std::string& out, int depth);
    bool plain_name(atom_t name, std::string& out);
    bool decide(atom_t name, const char* chars, size_t length);

    static constexpr int kMaxDepth = 64;
    static constexpr std::size_t kMaxNames = 10000;

    std::unordered_map<atom_t, bool> plain_names_;
    const Predicate current_op_{"user", "current_op", 3};
};

}  // namespace indigologd::prolog
