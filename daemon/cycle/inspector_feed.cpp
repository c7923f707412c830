#include "cycle/inspector_feed.hpp"

#include "log/log.hpp"
#include "prolog/frame.hpp"
#include "prolog/prolog_error.hpp"
#include "prolog/terms.hpp"

namespace indigologd::cycle {

void InspectorFeed::step_started() {
    started_ = std::chrono::steady_clock::now();
    inspector_.board().step_started();
}

void InspectorFeed::step_ended(bool counted) {
    inspector_.board().step_ended();
    if (!counted) return;
    last_elapsed_ms_ = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - started_).count();
    ++steps_;
}

void InspectorFeed::publish(term_t program, term_t history, long history_length, bool idle) {
    const auto begun = std::chrono::steady_clock::now();
    if (!idle && begun < next_allowed_) return;
    prolog::Frame frame;  // nothing it makes outlives it
    auto snapshot = std::make_shared<inspector::Snapshot>();
    snapshot->program = prolog::text_of(program);
    if (snapshot->program.size() > kProgramChars) {
        snapshot->program.resize(kProgramChars);
        snapshot->program += " ...";
    }
    snapshot->history_length = history_length;
    // Fluents change only when something enters the history.
    if (history_length != fluents_length_ || !last_fluents_) {
        try {
            last_fluents_ = std::make_shared<const nlohmann::ordered_json>(fluents_.read(history));
        } catch (const prolog::PrologError& error) {
            if (!warned_) log::warn("inspector") << "no fluent values: " << error.what();
            warned_ = true;
            last_fluents_ = std::make_shared<const nlohmann::ordered_json>(nlohmann::ordered_json::object());
        }
        fluents_length_ = history_length;
    }
    snapshot->fluents = last_fluents_;
    snapshot->step_elapsed_ms = last_elapsed_ms_;
    snapshot->steps = steps_;
    snapshot->trace_seq = inspector_.ring().last_seq();
    inspector_.board().publish(std::move(snapshot));
    const auto done = std::chrono::steady_clock::now();
    next_allowed_ = done + (done - begun) * (kBudget - 1);
}

}  // namespace indigologd::cycle
