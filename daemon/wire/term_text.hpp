#pragma once
// Lexical work on Prolog term text as it crosses the wire: where a term
// ends, whether it is plausibly one term, and how its arguments split.
// This is deliberately not a Prolog reader (the daemon parses codes with
// SWI-Prolog's own reader later, as data); it only has to find frame
// boundaries without being fooled by quotes, 0'c codes and brackets, and to
// refuse text that no reader could take (an unquoted atom with a space), so
// that such a frame costs one error and not the connection. Pure functions:
// no Prolog, no I/O, so the device SDK can link them too.
#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace indigologd::wire {

struct TermScan {
    enum class Status {
        complete,    // a term ends at `length` (after its full stop and layout)
        incomplete,  // more bytes are needed
        too_deep,    // brackets nest deeper than allowed
    };
    Status status = Status::incomplete;
    std::size_t length = 0;
};

// Where the first term of `bytes` ends: a full stop followed by a layout
// character, outside quotes, not part of a symbol atom or a 0'c code.
// Comments are not recognized: frames carry none, and a stray `%` must not
// swallow the frames that follow it.
//
// `progress`, when given, carries the scan over calls on a growing buffer
// (the same first byte, more bytes at the end): each call then reads only
// the new bytes, so a frame arriving a few bytes at a time costs linear
// time, not quadratic. It is reset when a term is found.
struct TermScanProgress {
    std::size_t offset = 0;  // where to go on reading
    std::size_t depth = 0;   // bracket depth there
    std::size_t inner = 0;   // inside a quoted item starting at offset: where to go on
};
TermScan find_term_end(std::string_view bytes, std::size_t max_depth, TermScanProgress* progress = nullptr);

// Empty when `text` (a term without its full stop) has balanced brackets,
// closed quotes, known characters and no two operands side by side
// (`Hello World`); otherwise a one-line reason.
std::string check_term_syntax(std::string_view text, std::size_t max_depth);

// True when `text` has a variable outside quotes (`on(X)`, `_`): codes and
// outcomes from the network must be ground data.
bool has_variable(std::string_view text);

// The trimmed texts of the comma-separated items directly inside the
// brackets that open at text[0] and close at its end: `[a, f(b,c)]` gives
// {"a", "f(b,c)"}. Empty when the text is not such a bracketed group (check
// syntax first). `[]` or `()` give an empty list too: callers check sizes.
std::vector<std::string> split_bracketed(std::string_view text);

// The leading name of `text` when it is an atom or a compound in
// functional notation (`execute(1, up)` gives "execute"); empty otherwise.
std::string leading_functor(std::string_view text);

// `text` when it is a plain atom (lowercase, alphanumerics), else quoted.
std::string quote_atom(std::string_view text);

std::string_view trim(std::string_view text);
// Prolog layout: space, tab, newline, carriage return, form feed, vertical tab.
bool is_layout_char(char c);

}  // namespace indigologd::wire
