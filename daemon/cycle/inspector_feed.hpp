#pragma once
// What the cycle tells the inspector (--http-port): after each step, a
// Snapshot of the remaining program, the history's length, the fluent
// values and the step's think time, published to the inspector's board.
// It runs on the cycle's thread and costs it a program print and, when an
// entry entered the history since the last one, a fluent evaluation; the
// HTTP side only ever reads what was published.
#include <SWI-Prolog.h>

#include <chrono>
#include <memory>

#include "cycle/fluent_reader.hpp"
#include "inspector/inspector.hpp"

namespace indigologd::cycle {

class InspectorFeed {
public:
    explicit InspectorFeed(inspector::Inspector& inspector) : inspector_(inspector) {}

    void step_started();
    // counted: the step was computed to its end (not interrupted).
    void step_ended(bool counted);
    // After a step, when the cycle pauses or waits: what it has now.
    void publish(term_t program, term_t history, long history_length);

    // The program text shown is cut here (a program can be a large term).
    static constexpr std::size_t kProgramChars = 20000;

private:
    inspector::Inspector& inspector_;
    FluentReader fluents_;
    std::shared_ptr<const nlohmann::ordered_json> last_fluents_;
    long fluents_length_ = -1;  // history length of last_fluents_
    std::chrono::steady_clock::time_point started_{};
    double last_elapsed_ms_ = 0;
    long steps_ = 0;
    bool warned_ = false;
};

}  // namespace indigologd::cycle
