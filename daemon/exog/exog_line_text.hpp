#pragma once
// What a port line says before any Prolog sees it: plain term text, or a JSON
// line {"exog":"TERM"} unwrapped to its term text. Pure, so it is tested
// without sockets.
#include <string>
#include <string_view>

namespace indigologd::exog {

struct ExogLineText {
    bool ok = false;
    std::string text;   // ok: the term text to hand to the handler
    std::string error;  // not ok: the reason, for an "error REASON" reply
};

// Unwraps JSON lines and refuses bytes that are not UTF-8 (the term reader
// would otherwise guess an encoding). A line that starts with `{` but is not
// JSON is left to the term reader: `{a}` is a Prolog term.
ExogLineText exog_line_text(std::string_view line);

// True when `bytes` is well-formed UTF-8.
bool is_valid_utf8(std::string_view bytes);

// A short, printable rendering of untrusted bytes for log lines.
std::string line_excerpt(std::string_view line, std::size_t max_chars = 80);

}  // namespace indigologd::exog
