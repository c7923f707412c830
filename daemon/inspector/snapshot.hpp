#pragma once
// What the cycle publishes after each step for the inspector to show: the
// remaining program, the history's length, the fluent values and the step's
// think time. Immutable once published; readers share it by pointer.
#include <memory>
#include <string>

#include <nlohmann/json.hpp>

namespace indigologd::inspector {

struct Snapshot {
    std::string program;                 // the remaining program, term text
    long history_length = 0;             // entries in the history, rolled ones included
    // Ground fluent (term text) -> value (term text), as the trace's debug
    // records write them. Shared with the previous snapshot when no entry
    // entered the history since.
    std::shared_ptr<const nlohmann::ordered_json> fluents;
    double step_elapsed_ms = 0;          // the last computed step's think time
    long steps = 0;                      // steps computed so far (interrupted ones not counted)
    long trace_seq = 0;                  // the last trace record written before publishing
};

}  // namespace indigologd::inspector
