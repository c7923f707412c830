// reaction_device: the reaction benchmark's device (tests/bench/reaction.sh).
// It answers every action `ok` and, for each action, appends one line
// `CODE MONOTONIC_NS` to the file `stamps=FILE` the moment the order is
// decoded, so the benchmark can compare it with the client's send time
// (CLOCK_MONOTONIC is one clock for every process of the machine).
#include <fcntl.h>
#include <time.h>
#include <unistd.h>

#include <cstdio>
#include <iostream>
#include <string>

#include "indigolog_device/device_client.hpp"

using namespace indigologd::devices;

int main(int argc, char** argv) {
    DeviceOptions options;
    try {
        options = parse_device_options(argc, argv);
    } catch (const std::exception& e) {
        std::cerr << "reaction_device: " << e.what() << "\n";
        return 2;
    }
    const std::string path = options.setting("stamps");
    const int out = path.empty() ? -1 : ::open(path.c_str(), O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC, 0644);
    if (!path.empty() && out < 0) {
        std::perror("reaction_device: stamps file");
        return 2;
    }
    DeviceClient client(options, "pongdev");
    client.on_execute([&](const ActionRequest& order) {
        timespec now{};
        clock_gettime(CLOCK_MONOTONIC, &now);
        if (out >= 0) {
            char line[512];
            const int n = std::snprintf(line, sizeof line, "%s %lld\n", order.code.c_str(),
                                        static_cast<long long>(now.tv_sec) * 1000000000LL + now.tv_nsec);
            if (n > 0 && static_cast<std::size_t>(n) < sizeof line && ::write(out, line, n) != n)
                std::perror("reaction_device: write");
        }
        return std::string("ok");
    });
    try {
        client.connect();
    } catch (const std::exception& e) {
        std::cerr << "reaction_device: " << e.what() << "\n";
        return 1;
    }
    return client.run();
}
