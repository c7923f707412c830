#pragma once
#include <string>

namespace indigologd::cycle {

// How a run ended; each has its own exit code (0 finished, 1 failed, 3 fault).
enum class RunStatus { final, failed, halted, error };

inline const char* to_string(RunStatus status) {
    switch (status) {
        case RunStatus::final: return "final";
        case RunStatus::failed: return "failed";
        case RunStatus::halted: return "halted";
        case RunStatus::error: return "error";
    }
    return "error";
}

inline int exit_code(RunStatus status) {
    switch (status) {
        case RunStatus::final: return 0;
        case RunStatus::halted: return 0;  // stopped on request (SIGINT/SIGTERM): a clean end
        case RunStatus::failed: return 1;
        case RunStatus::error: return 3;
    }
    return 3;
}

}  // namespace indigologd::cycle
