#pragma once
#include <atomic>
#include <chrono>
#include <cstdint>

namespace indigologd::prolog {

// Aborts the step the cycle is computing (trans/final, possibly a long
// search) when an exogenous event arrives, and nothing else.
//
// raise() may be called from any thread. It delivers a Prolog signal to the
// cycle's engine (PL_thread_raise); the handler runs synchronously in that
// engine and throws indigologd_interrupt(Generation) only when the step that
// was running at raise() time is still the one running. Each step has a new
// generation, so a signal that arrives late (after its step ended, during a
// roll forward, handle_sensing or the next step) is ignored.
class StepInterrupt {
public:
    // Installs the handler. Call on the cycle's thread, once per process.
    StepInterrupt();
    StepInterrupt(const StepInterrupt&) = delete;
    StepInterrupt& operator=(const StepInterrupt&) = delete;
    ~StepInterrupt();

    // Cycle thread: the queries between begin and end may be interrupted.
    void begin_step();
    void end_step();
    bool step_active() const { return active_.load(); }

    // Any thread: interrupt the step running now, if there is one.
    // Returns true when a signal was sent.
    bool raise();

    std::uint64_t generation() const { return generation_.load(); }

    // When the handler last threw out of a step (steady clock; epoch when
    // never): splits an interrupt's latency into delivery and unwinding.
    std::chrono::steady_clock::time_point last_thrown() const {
        return std::chrono::steady_clock::time_point(std::chrono::steady_clock::duration(thrown_at_.load()));
    }

private:
    static void on_signal(int sig);

    int thread_id_;
    int signal_;
    std::atomic<std::uint64_t> generation_{0};
    std::atomic<std::uint64_t> raised_generation_{0};
    std::atomic<bool> active_{false};
    std::atomic<std::chrono::steady_clock::rep> thrown_at_{0};
};

}  // namespace indigologd::prolog
