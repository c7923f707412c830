// step_us_h100, step_us_h10k, step_us_h100k: median microseconds per cycle
// step of a loop of primitive actions over a 10-fluent domain, once the
// history holds 100, 10 000 and 100 000 actions, with default progression.
// The real cycle and embedded Prolog; the internal device executes.
//
// A step is the time between two consecutive action executions: roll
// forward, exogenous check, final, trans, routing and execution. Wall time
// (step_us_*) and, because machines here are shared and noisy, the cycle
// thread's own CPU time (step_cpu_us_*), which other load does not inflate.
#include <SWI-Prolog.h>

#include <time.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <string>
#include <vector>

#include "cycle/cycle.hpp"
#include "cycle/exog_queue.hpp"
#include "em/internal_device.hpp"
#include "log/log.hpp"
#include "prolog/runtime.hpp"
#include "trace/trace_writer.hpp"

using namespace indigologd;
using Clock = std::chrono::steady_clock;

namespace {

constexpr long kWindow = 200;  // steps measured after each mark
const long kMarks[] = {100, 10000, 100000};
const char* kNames[] = {"step_us_h100", "step_us_h10k", "step_us_h100k"};
const char* kCpuNames[] = {"step_cpu_us_h100", "step_cpu_us_h10k", "step_cpu_us_h100k"};

class TimingDevice : public em::ActionExecutor {
public:
    explicit TimingDevice(long total) : total_(total) {
        stamps_.reserve(total + 1);
        cpu_stamps_.reserve(total + 1);
    }
    void stop_with(cycle::Cycle* cycle) { cycle_ = cycle; }
    em::ActionOutcome execute(const em::ActionOrder& order) override {
        stamps_.push_back(Clock::now());
        timespec cpu{};
        clock_gettime(CLOCK_THREAD_CPUTIME_ID, &cpu);
        cpu_stamps_.push_back(cpu.tv_sec * 1e6 + cpu.tv_nsec / 1e3);
        if (static_cast<long>(stamps_.size()) >= total_ && cycle_) cycle_->request_stop();
        return device_.execute(order);
    }
    double median_us(long from) const {
        std::vector<double> steps;
        for (long i = from; i < from + kWindow && i + 1 < static_cast<long>(stamps_.size()); ++i)
            steps.push_back(std::chrono::duration<double, std::micro>(stamps_[i + 1] - stamps_[i]).count());
        return median(steps);
    }
    double median_cpu_us(long from) const {
        std::vector<double> steps;
        for (long i = from; i < from + kWindow && i + 1 < static_cast<long>(cpu_stamps_.size()); ++i)
            steps.push_back(cpu_stamps_[i + 1] - cpu_stamps_[i]);
        return median(steps);
    }
    // Mean over the whole run: batched rolling shows here, not in medians.
    double mean_us() const {
        if (stamps_.size() < 2) return -1;
        return std::chrono::duration<double, std::micro>(stamps_.back() - stamps_.front()).count() /
               static_cast<double>(stamps_.size() - 1);
    }
    static double median(std::vector<double> values) {
        if (values.empty()) return -1;
        std::nth_element(values.begin(), values.begin() + values.size() / 2, values.end());
        return values[values.size() / 2];
    }

private:
    long total_;
    cycle::Cycle* cycle_ = nullptr;
    em::InternalDevice device_;
    std::vector<Clock::time_point> stamps_;
    std::vector<double> cpu_stamps_;
};

}  // namespace

int main(int argc, char** argv) {
    log::set_level(log::Level::warn);
    std::string domain = argc > 1 ? argv[1] : std::string(TEST_SOURCE_DIR) + "/tests/bench/step_domain.pl";
    prolog::Runtime::initialize(argv[0]);
    prolog::Runtime::load_user_files({domain});

    const long total = kMarks[2] + kWindow + 2;
    TimingDevice device(total);
    trace::TraceWriter no_trace("");
    cycle::ExogQueue queue;
    cycle::Cycle cycle(device, no_trace, queue);
    device.stop_with(&cycle);
    auto started = Clock::now();
    cycle.run({});
    double seconds = std::chrono::duration<double>(Clock::now() - started).count();

    double first = 0;
    for (int i = 0; i < 3; ++i) {
        double median = device.median_us(kMarks[i]);
        if (i == 0) first = median;
        std::printf("%s: %.2f us\n", kNames[i], median);
    }
    for (int i = 0; i < 3; ++i)
        std::printf("%s: %.2f us\n", kCpuNames[i], device.median_cpu_us(kMarks[i]));
    std::printf("step_ratio_h100k_h100: %.2f ratio\n", device.median_us(kMarks[2]) / first);
    std::printf("step_us_mean: %.2f us\n", device.mean_us());
    std::printf("step_actions_per_s: %.0f actions/s\n", total / seconds);
    PL_cleanup(0);
    return 0;
}
