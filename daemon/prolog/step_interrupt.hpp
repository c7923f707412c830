#pragma once
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <mutex>
#include <thread>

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
//
// The exception the handler throws can be lost: SWI-Prolog runs the
// handler inside a foreign predicate that checks for signals, and when
// that predicate still succeeds, SWI clears the exception with a warning
// ("foreign predicate ... did not clear exception"); the step then runs
// on, and a search that never ends would never react again. So a thread
// of the interrupt's own sends the signal again while the step it was
// raised for is still running: after 50 ms (up to 100 ms for a raise made
// while it watched an earlier one), then at doubling intervals up to half
// a second. A delivered signal ends its step long before that.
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

    // How many times a signal was sent again because its step ran on.
    std::uint64_t resent() const { return resent_.load(); }

    // When the handler last threw out of a step (steady clock; epoch when
    // never): splits an interrupt's latency into delivery and unwinding.
    std::chrono::steady_clock::time_point last_thrown() const {
        return std::chrono::steady_clock::time_point(std::chrono::steady_clock::duration(thrown_at_.load()));
    }

private:
    static void on_signal(int sig);
    // The re-sender thread: waits for a raise, then sends the signal again
    // while that raise's step is still running.
    void resend_while_running();

    static constexpr std::chrono::milliseconds kFirstResend{50};
    static constexpr std::chrono::milliseconds kLongestResend{500};

    int thread_id_;
    int signal_;
    std::atomic<std::uint64_t> generation_{0};
    std::atomic<std::uint64_t> raised_generation_{0};
    std::atomic<bool> active_{false};
    std::atomic<std::chrono::steady_clock::rep> thrown_at_{0};
    std::atomic<std::uint64_t> resent_{0};

    std::mutex resend_mutex_;
    std::condition_variable resend_wanted_;
    std::uint64_t resend_generation_ = 0;  // the generation last raised (0: none to watch)
    bool resend_stop_ = false;
    bool resender_idle_ = false;  // waiting for a raise (raise() wakes it only then)
    std::thread resender_;
};

}  // namespace indigologd::prolog
