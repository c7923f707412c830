#pragma once
// The lines most clients send — `ping(12)`, `door_open(kitchen)`, `tick` —
// read without the Prolog reader: a name, optionally with arguments that are
// names, integers or such terms again, written without layout, exactly as
// writeq/1 writes them. Everything else (quotes, operators, layout, lists,
// strings, variables, floats) is "not plain" and left to the full check in
// prolog/em/exog_port.pl, which decides the same for every line read here
// (tests/unit/cycle/exog_line_check_test.cpp compares both).
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace indigologd::cycle {

class PlainTermLine {
public:
    // One node of the term, in preorder: a compound's arguments follow it.
    struct Node {
        enum class Kind { atom, integer, compound } kind;
        std::string_view name;  // atom or functor name (a view into the line)
        std::int64_t integer = 0;
        std::size_t arity = 0;
    };

    // The line read, or nothing when it is not plain or is deeper than
    // `max_depth` brackets. A final `.` is allowed; the term's text is the
    // line without it, which is then its canonical writeq/1 text.
    static std::optional<PlainTermLine> read(std::string_view line, std::size_t max_depth);

    const std::vector<Node>& nodes() const { return nodes_; }
    std::string_view text() const { return text_; }

private:
    bool term(std::size_t depth, std::size_t max_depth);
    bool name(std::string_view& out);
    bool integer(std::int64_t& out);

    std::string_view text_;
    std::size_t at_ = 0;
    std::vector<Node> nodes_;
};

}  // namespace indigologd::cycle
