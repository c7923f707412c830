#pragma once
// A token bucket over lines: a connection may send `burst` lines at once and
// `lines_per_second` on average. Protects the cycle's queue from one peer
// that floods, while a script sending thousands of events at once still fits.
#include <chrono>

namespace indigologd::exog {

class LineRateLimiter {
public:
    using Clock = std::chrono::steady_clock;
    // lines_per_second <= 0 disables the limit.
    LineRateLimiter(double lines_per_second, double burst, Clock::time_point now = Clock::now());

    // True when one more line at `now` is within the rate (and takes a token).
    bool allow(Clock::time_point now);

private:
    double rate_;
    double burst_;
    double tokens_;
    Clock::time_point last_;
};

}  // namespace indigologd::exog
