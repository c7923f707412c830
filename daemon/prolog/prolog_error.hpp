#pragma once
#include <stdexcept>
#include <string>

namespace indigologd::prolog {

// A Prolog exception, copied out of the engine and cleared there. `what()` is
// Prolog's own message text (for syntax errors: file:line:col and the reason).
class PrologError : public std::runtime_error {
public:
    enum class Kind { exception, interrupted };
    PrologError(std::string message, Kind kind = Kind::exception)
        : std::runtime_error(std::move(message)), kind_(kind) {}
    // True when the exception is the cycle's own step interrupt.
    bool interrupted() const { return kind_ == Kind::interrupted; }

private:
    Kind kind_;
};

}  // namespace indigologd::prolog
