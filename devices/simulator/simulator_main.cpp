// indigolog-simulator: the manual's simulator device (§5). It prints every
// action it is ordered to execute; sensing outcomes come from a script
// file, else from the person at the terminal (when stdin is one), else a
// default. Lines typed (or piped) on stdin are reported as exogenous events.
#include <unistd.h>

#include <chrono>
#include <condition_variable>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <mutex>
#include <optional>
#include <thread>

#include "wire/term_text.hpp"
#include "indigolog_device/device_client.hpp"
#include "simulator_script.hpp"

using namespace indigologd;
using namespace indigologd::devices;

namespace {

const char* const kUsage =
    "usage: indigolog-simulator host=H port=P [script=FILE] [default=OUTCOME]\n"
    "                           [delay_ms=N [delay_code=CODE]] [pidfile=FILE] [name=NAME] [quiet=1] [--json]\n"
    "                           [stand_in=DEVICE]\n"
    "  stand_in=DEVICE: the simulator speaks for a device that is not available here\n"
    "  (hardware, a remote service) and says so on stderr\n"
    "  (--host H --port P and --script FILE work too)\n"
    "  script lines: `look(3) on` (outcome of look(3)), `* 1` (any sensing action),\n"
    "                `@N on(5)` (report exogenous on(5) after N actions; @0 at start)\n"
    "  stdin: when a terminal, asked for outcomes; lines typed otherwise are exogenous events\n";

// Lines from stdin: an answer when the simulator is asking for one, an
// exogenous event otherwise.
class StdinReader {
public:
    explicit StdinReader(DeviceClient& client) : client_(client) {}

    void start() {
        std::thread([this] { loop(); }).detach();
    }

    // Asks the person at the terminal; nothing if stdin closes first.
    std::optional<std::string> ask(const std::string& question) {
        std::unique_lock<std::mutex> lock(mutex_);
        if (closed_) return std::nullopt;
        std::cout << question << std::flush;
        asking_ = true;
        answered_.wait(lock, [&] { return answer_.has_value() || closed_; });
        asking_ = false;
        std::optional<std::string> a = std::move(answer_);
        answer_.reset();
        return a;
    }

private:
    void loop() {
        std::string line;
        while (std::getline(std::cin, line)) {
            std::string text(wire::trim(line));
            if (!text.empty() && text.back() == '.') text.pop_back();
            if (text.empty()) continue;
            {
                std::lock_guard<std::mutex> lock(mutex_);
                if (asking_) {
                    answer_ = text;
                    answered_.notify_all();
                    continue;
                }
            }
            std::cout << client_.name() << ": exogenous event " << text << std::endl;
            client_.report_exog(text);
        }
        std::lock_guard<std::mutex> lock(mutex_);
        closed_ = true;
        answered_.notify_all();
    }

    DeviceClient& client_;
    std::mutex mutex_;
    std::condition_variable answered_;
    bool asking_ = false;
    bool closed_ = false;
    std::optional<std::string> answer_;
};

}  // namespace

int main(int argc, char** argv) {
    DeviceOptions options;
    SimulatorScript script;
    try {
        options = parse_device_options(argc, argv);
        if (options.flag("help")) {
            std::cout << kUsage;
            return 0;
        }
        if (!options.setting("script").empty()) script.load(options.setting("script"));
    } catch (const std::exception& e) {
        std::cerr << "indigolog-simulator: " << e.what() << "\n" << kUsage;
        return 2;
    }
    const std::string fallback = options.setting("default", "ok");
    const long delay_ms = std::atol(options.setting("delay_ms", "0").c_str());
    const std::string delay_code = SimulatorScript::normalize(options.setting("delay_code"));
    if (!options.setting("pidfile").empty()) std::ofstream(options.setting("pidfile")) << ::getpid() << "\n";

    const std::string stand_in = options.setting("stand_in");
    DeviceClient client(options, stand_in.empty() ? "simulator" : stand_in);
    if (!stand_in.empty())
        std::cerr << "indigolog-simulator: the real device " << stand_in
                  << " is not available here; the simulator stands in for it (actions printed, sensing `"
                  << options.setting("default", "ok") << "` unless scripted)" << std::endl;
    const bool interactive = ::isatty(0);
    StdinReader stdin_reader(client);
    long executed = 0;

    const bool quiet = options.flag("quiet");
    client.on_execute([&](const ActionRequest& order) {
        if (!quiet)
            std::cout << client.name() << ": action " << order.number << ": " << order.code
                      << (order.sensing ? " (sensing)" : "") << std::endl;
        if (delay_ms > 0 && (delay_code.empty() || delay_code == SimulatorScript::normalize(order.code)))
            std::this_thread::sleep_for(std::chrono::milliseconds(delay_ms));
        if (auto scripted = script.take_outcome(order.code, order.sensing)) return *scripted;
        if (!order.sensing) return std::string("ok");
        if (interactive)
            if (auto typed = stdin_reader.ask("outcome of " + order.code + "? ")) return *typed;
        return fallback;
    });
    client.on_executed([&](const ActionRequest& order, const std::string& outcome) {
        if (order.sensing && !quiet) std::cout << client.name() << ": outcome " << outcome << std::endl;
        ++executed;
        for (const std::string& code : script.exogenous_after(executed)) client.report_exog(code);
    });

    try {
        client.connect();
    } catch (const std::exception& e) {
        std::cerr << "indigolog-simulator: " << e.what() << "\n";
        return 1;
    }
    std::cout << client.name() << ": connected to " << options.host << ":" << options.port << std::endl;
    for (const std::string& code : script.exogenous_after(0)) client.report_exog(code);
    stdin_reader.start();
    const int rc = client.run();
    std::cout << client.name() << (rc == 0 ? ": terminated" : ": EM gone") << std::endl;
    std::fflush(nullptr);
    ::_exit(rc);  // the stdin reader may still be blocked in a read
}
