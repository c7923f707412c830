#pragma once
// The embedded default device: executes every action in-process. It is what
// runs an application that names no device, and what the environment
// manager falls back to for actions no how_to_execute/3 clause routes.
#include <deque>
#include <map>
#include <mutex>
#include <string>

#include "em/action_executor.hpp"

namespace indigologd::em {

class InternalDevice : public ActionExecutor {
public:
    static constexpr const char* kName = "internal";

    InternalDevice() = default;
    // Sensing outcomes from a script: one `Action Outcome` pair per line
    // (`look(3) on`), consumed in order for each action. Blank lines and
    // lines starting with `%` or `#` are skipped. Throws std::runtime_error
    // naming file:line for a line that is not a pair.
    void load_script(const std::string& path);
    void add_outcome(const std::string& action, const std::string& outcome);

    // Non-sensing actions succeed with outcome "ok". A sensing action takes
    // the next scripted outcome for it; with none left, it fails ("failed")
    // and the reason, naming the action, is logged.
    ActionOutcome execute(const ActionOrder& order) override;

    // The outcomes not consumed, by normalized action text: how many are
    // left of those added for it (the last ones added).
    std::map<std::string, std::size_t> remaining();

    // Spaces outside quotes do not matter: `go(a, b)` and `go(a,b)` match.
    static std::string normalize(const std::string& term);

private:
    std::mutex mutex_;
    std::map<std::string, std::deque<std::string>> outcomes_;
    long executed_ = 0;
    bool scripted_ = false;
};

}  // namespace indigologd::em
