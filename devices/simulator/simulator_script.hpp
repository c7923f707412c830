#pragma once
// The simulator's script file: what to answer and what to report, so that a
// run can be repeated without a person at the keyboard. One entry a line:
//   look(3) on        the next time look(3) is executed, its outcome is `on`
//   * 1               the next sensing action with no entry of its own: `1`
//   @2 on(5)          after the 2nd executed action, report exogenous on(5)
//                     (@0: right after connecting)
// Blank lines and lines starting with `%` or `#` are skipped. Entries are
// used once each, in file order.
#include <optional>
#include <string>
#include <vector>

namespace indigologd::devices {

class SimulatorScript {
public:
    // Throws std::runtime_error naming file:line for a line it cannot read.
    void load(const std::string& path);
    void add_line(const std::string& line, const std::string& where);

    // The scripted outcome for `code`, consumed; nothing when none is left.
    // `*` entries answer only when `any_allowed` (sensing actions).
    std::optional<std::string> take_outcome(const std::string& code, bool any_allowed);
    // The exogenous codes to report once `executed` actions have been done.
    std::vector<std::string> exogenous_after(long executed) const;

    // `f(a, b)` and `f(a,b)` are the same action: layout outside quotes is dropped.
    static std::string normalize(const std::string& term);

private:
    struct Outcome {
        std::string action;  // normalized; "*" for any
        std::string outcome;
        bool used = false;
    };
    struct Exogenous {
        long after = 0;
        std::string code;
    };
    std::vector<Outcome> outcomes_;
    std::vector<Exogenous> exogenous_;
};

}  // namespace indigologd::devices
