#pragma once
// What a listening port does when accept() fails (out of descriptors:
// EMFILE, ENFILE; out of memory: ENOBUFS, ENOMEM). Retrying at once only
// fails again, as fast as the CPU allows, with a log line each time; so the
// port waits, from `first` doubling up to `most`, and logs the first failure
// of a run, then at most one line per `log_every` (with how many it did not
// log), and one line when an accept succeeds again. Pure: the caller owns
// the timer and the clock.
#include <chrono>
#include <string>

namespace indigologd::wire {

class AcceptBackoff {
public:
    using Clock = std::chrono::steady_clock;

    explicit AcceptBackoff(std::chrono::milliseconds first = std::chrono::milliseconds(50),
                           std::chrono::milliseconds most = std::chrono::milliseconds(1000),
                           std::chrono::milliseconds log_every = std::chrono::milliseconds(10000));

    struct Retry {
        std::chrono::milliseconds delay{0};  // wait this long before accepting again
        bool log = false;                    // log this failure ...
        long unlogged = 0;                   // ... saying how many were not logged since the last line
    };
    // One more failed accept at `now`.
    Retry failed(Clock::time_point now = Clock::now());
    // An accept succeeded: the next failure starts over. Returns how many
    // failures the run that ends here had (0: there was none).
    long succeeded();

    long failures() const { return failures_; }

private:
    std::chrono::milliseconds first_, most_, log_every_;
    std::chrono::milliseconds delay_{0};
    long failures_ = 0;
    long unlogged_ = 0;
    Clock::time_point last_log_{};
};

}  // namespace indigologd::wire
