// indigolog-elevator: a building for the elevator example. It executes the
// car's actions (up, down, open, close, off(N), toggle, ring), answers
// look(N) truthfully, and reports what happens in the building as
// exogenous events: call buttons lighting up (`on(N)`), `heat`, `cold`,
// `smoke`, at scripted times or at random (seeded, so runs repeat).
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <iostream>
#include <random>
#include <sstream>
#include <thread>
#include <vector>

#include "building.hpp"
#include "indigolog_device/device_client.hpp"

using namespace indigologd::devices;

namespace {

const char* const kUsage =
    "usage: indigolog-elevator host=H port=P [floors=10] [lowest=1] [start=1] [lit=3,5]\n"
    "                          [calls=MS:FLOOR,...] [heat=MS,...] [cold=MS,...] [smoke=MS,...]\n"
    "                          [random_ms=MEAN] [seed=1] [name=elevator] [--json]\n"
    "  times are milliseconds after connecting; random_ms > 0 adds random events\n";

struct Happening {
    long at_ms;
    std::string what;  // "on(N)", "heat", "cold", "smoke"
};

std::vector<std::string> split(const std::string& text, char sep) {
    std::vector<std::string> parts;
    std::stringstream in(text);
    std::string part;
    while (std::getline(in, part, sep))
        if (!part.empty()) parts.push_back(part);
    return parts;
}

std::vector<Happening> scripted(const DeviceOptions& o) {
    std::vector<Happening> all;
    for (const std::string& call : split(o.setting("calls"), ',')) {
        const auto ms_floor = split(call, ':');
        if (ms_floor.size() != 2) throw std::invalid_argument("calls entries are MS:FLOOR, not `" + call + "`");
        all.push_back({std::stol(ms_floor[0]), "on(" + std::to_string(std::stoi(ms_floor[1])) + ")"});
    }
    for (const char* kind : {"heat", "cold", "smoke"})
        for (const std::string& ms : split(o.setting(kind), ',')) all.push_back({std::stol(ms), kind});
    std::stable_sort(all.begin(), all.end(), [](const Happening& a, const Happening& b) { return a.at_ms < b.at_ms; });
    return all;
}

// Applies a happening to the building; the exogenous code to report, or "".
std::string happen(Building& building, const std::string& what) {
    if (what == "heat") building.heat();
    else if (what == "cold") building.cool();
    else if (what == "smoke") building.smoke();
    else if (what.rfind("on(", 0) == 0) {
        if (!building.call(std::stoi(what.substr(3)))) return {};
    }
    return what;
}

void run_happenings(DeviceClient& client, Building& building, std::vector<Happening> plan, long random_ms,
                    unsigned seed) {
    const auto start = std::chrono::steady_clock::now();
    std::mt19937 random(seed);
    std::exponential_distribution<double> gap(random_ms > 0 ? 1.0 / random_ms : 1.0);
    std::uniform_int_distribution<int> floor(building.lowest(), building.highest());
    std::uniform_int_distribution<int> kind(0, 9);
    double next_random = random_ms > 0 ? gap(random) : -1;
    std::size_t next = 0;
    for (;;) {
        long due;
        std::string what;
        const bool planned_first = next < plan.size() && (next_random < 0 || plan[next].at_ms <= next_random);
        if (planned_first) {
            due = plan[next].at_ms;
            what = plan[next++].what;
        } else if (next_random >= 0) {
            due = static_cast<long>(next_random);
            const int k = kind(random);
            what = k < 8 ? "on(" + std::to_string(floor(random)) + ")" : k == 8 ? "heat" : "smoke";
            next_random += gap(random);
        } else {
            return;
        }
        std::this_thread::sleep_until(start + std::chrono::milliseconds(due));
        const std::string code = happen(building, what);
        if (code.empty()) continue;
        std::cout << client.name() << ": " << code << " (" << building.describe() << ")" << std::endl;
        if (!client.report_exog(code)) return;
    }
}

}  // namespace

int main(int argc, char** argv) {
    DeviceOptions options;
    std::vector<Happening> plan;
    int lowest = 1, highest = 10, start = 1;
    try {
        options = parse_device_options(argc, argv);
        if (options.flag("help")) {
            std::cout << kUsage;
            return 0;
        }
        lowest = std::stoi(options.setting("lowest", "1"));
        highest = std::stoi(options.setting("floors", "10")) + lowest - 1;
        start = std::stoi(options.setting("start", std::to_string(lowest)));
        plan = scripted(options);
    } catch (const std::exception& e) {
        std::cerr << "indigolog-elevator: " << e.what() << "\n" << kUsage;
        return 2;
    }
    Building building(lowest, highest, start);
    for (const std::string& f : split(options.setting("lit"), ',')) building.call(std::stoi(f));

    DeviceClient client(options, "elevator");
    client.on_execute([&](const ActionRequest& order) {
        const std::string outcome = building.execute(order.code);
        std::cout << client.name() << ": action " << order.number << ": " << order.code << " -> " << outcome << " ("
                  << building.describe() << ")" << std::endl;
        return outcome;
    });
    try {
        client.connect();
    } catch (const std::exception& e) {
        std::cerr << "indigolog-elevator: " << e.what() << "\n";
        return 1;
    }
    std::cout << client.name() << ": connected; " << building.describe() << std::endl;
    const long random_ms = std::atol(options.setting("random_ms", "0").c_str());
    const unsigned seed = static_cast<unsigned>(std::stoul(options.setting("seed", "1")));
    std::thread([&] { run_happenings(client, building, plan, random_ms, seed); }).detach();
    const int rc = client.run();
    std::cout << client.name() << (rc == 0 ? ": terminated" : ": EM gone") << std::endl;
    std::fflush(nullptr);
    ::_exit(rc);  // the happenings thread may be asleep
}
