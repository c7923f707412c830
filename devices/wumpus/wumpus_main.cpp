// indigolog-wumpus: the Wumpus world as a device manager. It executes the
// agent's actions (enter, moveFwd, turn, shootFwd, pickGold, climb, reset),
// answers smell, senseBreeze and senseGold (also senseGlitter) with 1 or 0,
// reports `scream` when the arrow kills the Wumpus, and answers `failed`
// when the agent walks into a pit or a live Wumpus. It prints the grid as
// the agent moves (on stderr; quiet=1 for none) and, when the EM lets it
// go, a result line on stdout (and appended to result=FILE).
//
// rules=legacy plays by the rules of the 2002-2015 standard device
// (Env/env_wumpus.pl, see WumpusRules): what legacy Wumpus domains expect
// when their main file asks for virtual_wumpus. Then `scream` is reported
// before the outcome of the shot that caused it, so that it is in the EM's
// queue when the agent takes its next step (the old device did the same).
#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <iostream>
#include <mutex>
#include <random>

#include "indigolog_device/device_client.hpp"
#include "wumpus_world.hpp"

using namespace indigologd::devices;

namespace {

const char* const kUsage =
    "usage: indigolog-wumpus host=H port=P [size=8] [ppits=10] [nogolds=1] [seed=1]\n"
    "                        [world=FILE] [quiet=1] [result=FILE] [name=wumpus] [--json]\n"
    "                        [rules=own|legacy]\n"
    "  rules=legacy without seed=N draws a new random world every run (its seed is printed)\n"
    "  world=FILE plays the fixed world of FILE (lines `size N`, `wumpus X Y`,\n"
    "  `pit X Y`, `gold X Y`) instead of a random world from size/ppits/nogolds/seed\n";

WorldLayout chosen_world(const DeviceOptions& o) {
    const std::string file = o.setting("world");
    if (!file.empty()) return WumpusWorld::load(file);
    if (o.setting("rules") == "legacy") {
        // The old device drew a new world every run: without seed=N so do
        // we (the seed is in the world's id, printed at the start and in
        // the result line, so that a run can be played again).
        const std::string seed = o.setting("seed");
        const unsigned long s = seed.empty() ? static_cast<unsigned long>(std::random_device{}() % 1000000) + 1
                                             : std::stoul(seed);
        return WumpusWorld::generate_legacy(std::stoi(o.setting("size", "8")), std::stoi(o.setting("ppits", "10")),
                                            std::stoi(o.setting("nogolds", "1")), s);
    }
    return WumpusWorld::generate(std::stoi(o.setting("size", "8")), std::stoi(o.setting("ppits", "10")),
                                 std::stoi(o.setting("nogolds", "1")), std::stoul(o.setting("seed", "1")));
}

void write_result(const WumpusWorld& world, const std::string& file) {
    const std::string line = world.result_line();
    std::cout << line << std::endl;
    if (file.empty()) return;
    std::ofstream out(file, std::ios::app);
    out << line << "\n";
}

}  // namespace

int main(int argc, char** argv) {
    DeviceOptions options;
    WorldLayout layout;
    WumpusRules rules = WumpusRules::own;
    try {
        options = parse_device_options(argc, argv);
        if (options.flag("help")) {
            std::cout << kUsage;
            return 0;
        }
        const std::string rules_name = options.setting("rules", "own");
        if (rules_name == "legacy")
            rules = WumpusRules::legacy;
        else if (rules_name != "own")
            throw std::invalid_argument("rules=own or rules=legacy, not rules=" + rules_name);
        layout = chosen_world(options);
    } catch (const std::exception& e) {
        std::cerr << "indigolog-wumpus: " << e.what() << "\n" << kUsage;
        return 2;
    }
    WumpusWorld world(std::move(layout), rules);
    std::mutex mutex;
    const bool quiet = options.flag("quiet");

    DeviceClient client(options, "wumpus");
    client.on_execute([&](const ActionRequest& order) {
        std::lock_guard<std::mutex> lock(mutex);
        const std::string outcome = world.execute(order.code);
        if (!quiet)
            std::cerr << client.name() << ": action " << order.number << ": " << order.code << " -> " << outcome
                      << "\n" << world.render() << std::flush;
        if (world.rules() == WumpusRules::legacy && world.take_scream()) {
            if (!quiet) std::cerr << client.name() << ": scream" << std::endl;
            client.report_exog("scream");  // before the outcome, which the SDK sends on our return
        }
        return outcome;
    });
    client.on_executed([&](const ActionRequest&, const std::string&) {
        bool scream;
        {
            std::lock_guard<std::mutex> lock(mutex);
            scream = world.take_scream();
        }
        if (scream) {
            if (!quiet) std::cerr << client.name() << ": scream" << std::endl;
            client.report_exog("scream");
        }
    });
    try {
        client.connect();
    } catch (const std::exception& e) {
        std::cerr << "indigolog-wumpus: " << e.what() << "\n";
        return 1;
    }
    if (!quiet) std::cerr << client.name() << ": connected; world " << world.layout().id << "\n" << world.render();
    else if (rules == WumpusRules::legacy) std::cerr << client.name() << ": world " << world.layout().id << std::endl;
    const int rc = client.run();
    {
        std::lock_guard<std::mutex> lock(mutex);
        write_result(world, options.setting("result"));
    }
    std::fflush(nullptr);
    return rc;
}
