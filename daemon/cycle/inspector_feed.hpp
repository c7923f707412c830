#pragma once
// What the cycle tells the inspector (--http-port): after each step, a
// Snapshot of the remaining program, the history's length, the fluent
// values and the step's think time, published to the inspector's board.
// It runs on the cycle's thread and costs it a program print and, when an
// entry entered the history since the last one, a fluent evaluation (which
// regresses over the history: the dear part). So that a fast agent is not
// slowed by more than a few percent, a step's snapshot is skipped when the
// last one took more than 1/kBudget of the time since; one is always
// published when the cycle is about to wait or pause, so an idle agent is
// always shown as it is. The HTTP side only ever reads what was published.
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
    // idle: the cycle is about to wait; published whatever the budget.
    void publish(term_t program, term_t history, long history_length, bool idle);

    // Publishing may take 1/kBudget of the cycle's time at most (idle ones aside).
    static constexpr int kBudget = 50;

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
    std::chrono::steady_clock::time_point next_allowed_{};  // the budget's next free moment
    bool warned_ = false;
};

}  // namespace indigologd::cycle
