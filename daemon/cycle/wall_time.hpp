#pragma once
// The wall-clock time of a steady-clock instant taken a moment ago: what an
// event's `arrived` field in the trace says (the steady clock is what the
// port and the broker stamp lines with, since it never jumps).
#include <chrono>

namespace indigologd::cycle {

inline std::chrono::system_clock::time_point wall_time_of(std::chrono::steady_clock::time_point received) {
    const auto age = std::chrono::steady_clock::now() - received;
    return std::chrono::system_clock::now() - std::chrono::duration_cast<std::chrono::system_clock::duration>(age);
}

}  // namespace indigologd::cycle
