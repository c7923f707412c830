// em_roundtrip_us and em_actions_per_s: the environment manager ordering
// actions one after the other to a real device process (indigolog-simulator)
// over loopback TCP, each waiting for its sensing message, as the cycle
// does. The round trip is execute() called to execute() returned; the rate
// is actions over the whole run. The first and last tenth are compared to
// show that the cost per action does not grow with the run.
//
//   em_roundtrip_bench [--actions N] [--framing legacy|term|json]
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include "em/environment_manager.hpp"
#include "log/log.hpp"

using namespace indigologd;
using Clock = std::chrono::steady_clock;

namespace {

double quantile_us(std::vector<double> v, double q) {
    if (v.empty()) return 0;
    const std::size_t at = std::min(v.size() - 1, static_cast<std::size_t>(q * v.size()));
    std::nth_element(v.begin(), v.begin() + at, v.end());
    return v[at];
}
double median_us(std::vector<double> v) { return quantile_us(std::move(v), 0.5); }

}  // namespace

int main(int argc, char** argv) {
    long actions = 20000;
    std::string framing = "legacy";
    for (int i = 1; i + 1 < argc; i += 2) {
        if (std::strcmp(argv[i], "--actions") == 0) actions = std::atol(argv[i + 1]);
        if (std::strcmp(argv[i], "--framing") == 0) framing = argv[i + 1];
    }
    log::set_level(log::Level::warn);
    em::EnvironmentManagerConfig config;
    em::EnvironmentManager environment(config, nullptr, nullptr);
    em::DeviceSpec spec;
    spec.name = "sim";
    spec.command = std::string(TEST_BINARY_DIR) + "/indigolog-simulator quiet=1";
    if (framing == "json") spec.command += " --json";
    spec.framing = framing == "term" ? wire::Framing::modern_term : wire::Framing::legacy_term;
    if (!environment.start_device(spec)) {
        std::fprintf(stderr, "em_roundtrip_bench: the simulator did not start\n");
        return 1;
    }
    const em::ActionOrder order{"sim", "up", "up", false};
    for (int i = 0; i < 1000; ++i) environment.execute(order);  // warm up both sides

    std::vector<double> trips;
    trips.reserve(actions);
    long failed = 0;
    const auto start = Clock::now();
    for (long i = 0; i < actions; ++i) {
        const auto t0 = Clock::now();
        if (environment.execute(order).failed()) ++failed;
        trips.push_back(std::chrono::duration<double, std::micro>(Clock::now() - t0).count());
    }
    const double seconds = std::chrono::duration<double>(Clock::now() - start).count();
    const long tenth = std::max(1L, actions / 10);
    const double first = median_us({trips.begin(), trips.begin() + tenth});
    const double last = median_us({trips.end() - tenth, trips.end()});
    std::printf("actions %ld framing %s failed %ld seconds %.3f first_tenth_us %.1f last_tenth_us %.1f\n", actions,
                framing.c_str(), failed, seconds, first, last);
    std::printf("p90_us %.1f p99_us %.1f mean_us %.1f\n", quantile_us(trips, 0.9), quantile_us(trips, 0.99),
                seconds * 1e6 / actions);
    std::printf("em_roundtrip_us %.1f\n", median_us(trips));
    std::printf("em_actions_per_s %.0f\n", failed == 0 ? actions / seconds : 0.0);
    return failed == 0 ? 0 : 1;
}
