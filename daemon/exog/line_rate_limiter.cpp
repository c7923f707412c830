#include "exog/line_rate_limiter.hpp"

#include <algorithm>

namespace indigologd::exog {

LineRateLimiter::LineRateLimiter(double lines_per_second, double burst, Clock::time_point now)
    : rate_(lines_per_second), burst_(std::max(1.0, burst)), tokens_(burst_), last_(now) {}

bool LineRateLimiter::allow(Clock::time_point now) {
    if (rate_ <= 0) return true;
    if (now > last_) {
        const double elapsed = std::chrono::duration<double>(now - last_).count();
        tokens_ = std::min(burst_, tokens_ + elapsed * rate_);
        last_ = now;
    }
    if (tokens_ < 1.0) return false;
    tokens_ -= 1.0;
    return true;
}

}  // namespace indigologd::exog
