// The long-step watcher with short thresholds: a long step is reported
// once past `first` and again every `every`; a short one never; a new step
// starts its own count.
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <mutex>
#include <thread>
#include <vector>

#include "cycle/long_step_watch.hpp"

using indigologd::cycle::LongStepWatch;
using namespace std::chrono_literals;

namespace {

struct Reports {
    std::mutex mutex;
    std::vector<double> elapsed;  // seconds
    LongStepWatch::Report hook() {
        return [this](LongStepWatch::Clock::duration d) {
            std::lock_guard<std::mutex> lock(mutex);
            elapsed.push_back(std::chrono::duration<double>(d).count());
        };
    }
    std::size_t count() {
        std::lock_guard<std::mutex> lock(mutex);
        return elapsed.size();
    }
};

LongStepWatch::Timing timing() { return {200ms, 400ms, 10ms}; }

}  // namespace

TEST(LongStepWatch, AShortStepIsNotReported) {
    Reports reports;
    {
        LongStepWatch watch(timing(), reports.hook());
        for (int i = 0; i < 5; ++i) {
            watch.begin();
            std::this_thread::sleep_for(20ms);
            watch.end();
            std::this_thread::sleep_for(20ms);
        }
    }
    EXPECT_EQ(reports.count(), 0u);
}

TEST(LongStepWatch, ALongStepIsReportedPastFirstThenEveryPeriod) {
    Reports reports;
    {
        LongStepWatch watch(timing(), reports.hook());
        watch.begin();
        std::this_thread::sleep_for(1100ms);  // reports near 0.2, 0.6 and 1.0 s
        watch.end();
        std::this_thread::sleep_for(500ms);  // ended: no more
    }
    ASSERT_GE(reports.count(), 2u);
    EXPECT_GE(reports.elapsed[0], 0.2);
    EXPECT_GE(reports.elapsed[1] - reports.elapsed[0], 0.4);
}

TEST(LongStepWatch, EachLongStepIsReported) {
    Reports reports;
    {
        LongStepWatch watch(timing(), reports.hook());
        std::size_t before = 0;
        for (int i = 0; i < 2; ++i) {
            watch.begin();
            std::this_thread::sleep_for(350ms);  // a report each
            watch.end();
            std::this_thread::sleep_for(50ms);
            EXPECT_GT(reports.count(), before) << "step " << i;
            before = reports.count();
        }
    }
}
