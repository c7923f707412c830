#include "cycle/long_step_watch.hpp"

#include <cstdio>

#include "log/log.hpp"

namespace indigologd::cycle {

namespace {
void warn(LongStepWatch::Clock::duration elapsed) {
    char seconds[32];
    std::snprintf(seconds, sizeof seconds, "%.1f", std::chrono::duration<double>(elapsed).count());
    log::warn("cycle") << "the step has been thinking for " << seconds
                       << " s (a search, a long test or a loop without actions?)";
}
}  // namespace

LongStepWatch::LongStepWatch(Report report) : LongStepWatch(Timing{}, std::move(report)) {}

LongStepWatch::LongStepWatch(Timing timing, Report report)
    : timing_(timing), report_(report ? std::move(report) : Report(warn)) {
    thread_ = std::thread([this] { watch(); });
}

LongStepWatch::~LongStepWatch() {
    {
        std::lock_guard<std::mutex> lock(mutex_);
        stop_ = true;
    }
    stop_changed_.notify_all();
    thread_.join();
}

void LongStepWatch::watch() {
    Clock::rep step = 0;               // the step being watched (its start)
    Clock::duration next_report{};     // elapsed time of its next report
    std::unique_lock<std::mutex> lock(mutex_);
    while (!stop_changed_.wait_for(lock, timing_.tick, [this] { return stop_; })) {
        const Clock::rep started = started_.load(std::memory_order_relaxed);
        if (started == 0) {
            step = 0;
            continue;
        }
        if (started != step) {  // a new step
            step = started;
            next_report = timing_.first;
        }
        const Clock::duration elapsed = Clock::now() - Clock::time_point(Clock::duration(started));
        if (elapsed < next_report) continue;
        next_report = elapsed + timing_.every;
        lock.unlock();
        report_(elapsed);
        lock.lock();
    }
}

}  // namespace indigologd::cycle
