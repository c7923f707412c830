#include "wire/accept_backoff.hpp"

#include <algorithm>

namespace indigologd::wire {

AcceptBackoff::AcceptBackoff(std::chrono::milliseconds first, std::chrono::milliseconds most,
                             std::chrono::milliseconds log_every)
    : first_(first), most_(std::max(first, most)), log_every_(log_every) {}

AcceptBackoff::Retry AcceptBackoff::failed(Clock::time_point now) {
    Retry retry;
    delay_ = failures_ == 0 ? first_ : std::min(most_, delay_ * 2);
    retry.delay = delay_;
    if (failures_ == 0 || now - last_log_ >= log_every_) {
        retry.log = true;
        retry.unlogged = unlogged_;
        unlogged_ = 0;
        last_log_ = now;
    } else {
        ++unlogged_;
    }
    ++failures_;
    return retry;
}

long AcceptBackoff::succeeded() {
    const long failures = failures_;
    failures_ = 0;
    unlogged_ = 0;
    delay_ = std::chrono::milliseconds(0);
    return failures;
}

}  // namespace indigologd::wire
