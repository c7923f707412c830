#pragma once
// Says when a step thinks for long (issue 12): a person watching the log of
// an agent that seems stuck learns that it is computing, and for how long.
//
// The cycle marks a step's start and end (two atomic stores: nothing on its
// path waits); a timer thread of its own looks at the start time every
// `tick` and reports a step running longer than `first` once, then every
// `every` while it lasts.
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <functional>
#include <mutex>
#include <thread>

namespace indigologd::cycle {

class LongStepWatch {
public:
    using Clock = std::chrono::steady_clock;
    // Called on the watcher's thread with the step's elapsed time.
    using Report = std::function<void(Clock::duration elapsed)>;

    struct Timing {
        Clock::duration first = std::chrono::seconds(1);
        Clock::duration every = std::chrono::seconds(5);
        Clock::duration tick = std::chrono::milliseconds(100);
    };

    // Without a report: a warning in the log.
    explicit LongStepWatch(Report report = {});
    LongStepWatch(Timing timing, Report report);
    LongStepWatch(const LongStepWatch&) = delete;
    LongStepWatch& operator=(const LongStepWatch&) = delete;
    ~LongStepWatch();

    // The cycle's thread: a step starts, a step ends.
    void begin() { started_.store(Clock::now().time_since_epoch().count(), std::memory_order_relaxed); }
    void end() { started_.store(0, std::memory_order_relaxed); }

private:
    void watch();

    Timing timing_;
    Report report_;
    std::atomic<Clock::rep> started_{0};  // 0: no step
    std::mutex mutex_;
    std::condition_variable stop_changed_;
    bool stop_ = false;
    std::thread thread_;
};

}  // namespace indigologd::cycle
