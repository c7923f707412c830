#pragma once
// The fluent values at a history as one JSON object, from the projector's
// debug_snapshot/2 (Fluent-Value pairs): ground fluent (term text) -> value
// (term text), e.g. {"loc":"kitchen","light(3)":"on"}. Shared by the trace's
// debug records and the inspector's snapshots, so both say the same.
#include <SWI-Prolog.h>

#include <functional>
#include <string>

#include <nlohmann/json.hpp>

#include "prolog/predicate.hpp"

namespace indigologd::cycle {

class FluentReader {
public:
    using Each = std::function<void(const std::string& fluent, const std::string& value)>;
    // The thread of the cycle's engine. Throws PrologError when the projector
    // fails with an error; an empty object when it has no answer.
    nlohmann::ordered_json read(term_t history, const Each& each = {}) const;

private:
    const prolog::Predicate debug_snapshot_{"projector", "debug_snapshot", 2};
};

}  // namespace indigologd::cycle
