#pragma once
// What the exogenous port does with one line. The server frames lines and
// enforces limits; deciding what a line means (parsing it as a term, checking
// it against the domain, queueing it) is the handler's, which lives outside
// em/ because it needs Prolog and the cycle.
#include <chrono>
#include <string>
#include <string_view>

namespace indigologd::exog {

class ExogLineHandler {
public:
    virtual ~ExogLineHandler() = default;
    // Called on the server's thread, once per line, in arrival order.
    // `line` is the term text (JSON lines already unwrapped, no newline);
    // `received` is when the complete line was read from the socket.
    // Returns the one reply line, without newline: "ok TERM" or "error REASON".
    virtual std::string handle_line(std::string_view line,
                                    std::chrono::steady_clock::time_point received) = 0;
};

}  // namespace indigologd::exog
