// The environment manager against real device processes over real
// loopback TCP: our simulator and elevator, and two device managers written
// in Prolog the way the 2002-2015 and 2024-25 systems wrote them.
#include <gtest/gtest.h>

#include <signal.h>
#include <unistd.h>

#include <chrono>
#include <condition_variable>
#include <cstdio>
#include <fstream>
#include <future>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "em/device_process.hpp"
#include "em/environment_manager.hpp"

using namespace indigologd::em;
namespace wire = indigologd::wire;
using namespace std::chrono_literals;
using Clock = std::chrono::steady_clock;

namespace {

const std::string kSimulator = std::string(TEST_BINARY_DIR) + "/indigolog-simulator";
const std::string kElevator = std::string(TEST_BINARY_DIR) + "/indigolog-elevator";
const std::string kDevices = std::string(TEST_SOURCE_DIR) + "/tests/unit/em/devices";

// Keeps what the EM pushes, in order, and lets a test wait for it.
class CollectingSink : public ExogSink {
public:
    void push(ExogEvent event) override {
        std::lock_guard<std::mutex> lock(mutex_);
        events_.push_back(std::move(event));
        changed_.notify_all();
    }
    std::vector<ExogEvent> wait_for(std::size_t count, std::chrono::milliseconds limit = 5000ms) {
        std::unique_lock<std::mutex> lock(mutex_);
        changed_.wait_for(lock, limit, [&] { return events_.size() >= count; });
        return events_;
    }

private:
    std::mutex mutex_;
    std::condition_variable changed_;
    std::vector<ExogEvent> events_;
};

// The embedded device's stand-in: answers every order with its own code.
class EchoExecutor : public ActionExecutor {
public:
    ActionOutcome execute(const ActionOrder& order) override {
        ActionOutcome o;
        o.device = "internal";
        o.outcome = "echo(" + order.code + ")";
        return o;
    }
};

class EventLog {
public:
    void operator()(const DeviceEvent& e) {
        std::lock_guard<std::mutex> lock(mutex_);
        lines_.push_back(e.device + " " + device_event_name(e.kind));
    }
    bool has(const std::string& line) {
        std::lock_guard<std::mutex> lock(mutex_);
        for (const auto& l : lines_)
            if (l == line) return true;
        return false;
    }

private:
    std::mutex mutex_;
    std::vector<std::string> lines_;
};

std::string temp_file(const std::string& stem, const std::string& content) {
    char path[] = "/tmp/em_test_XXXXXX";
    const int fd = ::mkstemp(path);
    ::close(fd);
    const std::string name = std::string(path) + "_" + stem;
    std::rename(path, name.c_str());
    std::ofstream(name) << content;
    return name;
}

DeviceSpec spec(const std::string& name, const std::string& command,
                DeviceSpec::AddressArgs args = DeviceSpec::AddressArgs::legacy,
                wire::Framing framing = wire::Framing::legacy_term) {
    DeviceSpec s;
    s.name = name;
    s.command = command;
    s.address_args = args;
    s.framing = framing;
    return s;
}

ActionOrder order(const std::string& device, const std::string& code, bool sensing = true) {
    return ActionOrder{device, code, code, sensing};
}

EnvironmentManagerConfig quick_config() {
    EnvironmentManagerConfig c;
    c.action_timeout = 5000ms;
    c.connect_timeout = 5000ms;
    c.terminate_grace = 1000ms;
    return c;
}

long elapsed_ms(Clock::time_point since) {
    return std::chrono::duration_cast<std::chrono::milliseconds>(Clock::now() - since).count();
}

}  // namespace

TEST(EnvironmentManager, ListensOnAFreeLoopbackPort) {
    EnvironmentManager em(quick_config(), nullptr, nullptr);
    EXPECT_GT(em.port(), 0);
    EXPECT_EQ(em.host(), "127.0.0.1");
}

TEST(EnvironmentManager, RoutesActionsAndCorrelatesSensingByNumber) {
    const std::string script = temp_file("script", "look(1) on\nlook(1) off\nup failed\n* 7\n");
    CollectingSink sink;
    EnvironmentManager em(quick_config(), nullptr, &sink);
    ASSERT_TRUE(em.start_device(spec("sim", kSimulator + " script=" + script)));
    const ActionOutcome a = em.execute(order("sim", "look(1)"));
    const ActionOutcome b = em.execute(order("sim", "look( 1 )"));
    const ActionOutcome c = em.execute(order("sim", "down", false));
    const ActionOutcome d = em.execute(order("sim", "up", false));
    const ActionOutcome e = em.execute(order("sim", "look(9)"));
    EXPECT_EQ(a.outcome, "on");
    EXPECT_EQ(b.outcome, "off");
    EXPECT_EQ(c.outcome, "ok");
    EXPECT_TRUE(d.failed());
    EXPECT_EQ(e.outcome, "7");
    EXPECT_EQ(a.device, "sim");
    EXPECT_EQ(b.number, a.number + 1);
    EXPECT_EQ(e.number, a.number + 4);
    std::remove(script.c_str());
}

TEST(EnvironmentManager, InternalAndUnknownDevices) {
    EchoExecutor internal;
    EnvironmentManager em(quick_config(), &internal, nullptr);
    const ActionOutcome a = em.execute(order("internal", "jump"));
    EXPECT_EQ(a.outcome, "echo(jump)");
    EXPECT_EQ(a.number, 1);
    const auto start = Clock::now();
    const ActionOutcome b = em.execute(order("nowhere", "jump"));
    EXPECT_TRUE(b.failed());
    EXPECT_EQ(b.number, 2);
    EXPECT_LT(elapsed_ms(start), 100);
}

TEST(EnvironmentManager, NoSensingInTimeFailsTheActionOnly) {
    EnvironmentManagerConfig config = quick_config();
    config.action_timeout = 300ms;
    EnvironmentManager em(config, nullptr, nullptr);
    ASSERT_TRUE(em.start_device(spec("slow", kSimulator + " delay_ms=800 default=late")));
    const auto start = Clock::now();
    const ActionOutcome a = em.execute(order("slow", "look(1)"));
    EXPECT_TRUE(a.failed());
    EXPECT_GE(elapsed_ms(start), 280);
    EXPECT_LT(elapsed_ms(start), 700);
    EXPECT_TRUE(em.device_alive("slow"));
}

TEST(EnvironmentManager, LateSensingIsNotTakenForTheNextAction) {
    EnvironmentManagerConfig config = quick_config();
    config.action_timeout = 400ms;
    EnvironmentManager em(config, nullptr, nullptr);
    const std::string script = temp_file("late", "look(1) first\nlook(2) second\n");
    ASSERT_TRUE(em.start_device(spec("slow", kSimulator + " delay_ms=600 'delay_code=look(1)' script=" + script)));
    // Action 1 times out at 400 ms; action 2, sent then, is answered right
    // after action 1's late `first`, which must not be taken for its own.
    EXPECT_TRUE(em.execute(order("slow", "look(1)")).failed());
    EXPECT_EQ(em.execute(order("slow", "look(2)")).outcome, "second");
    std::remove(script.c_str());
}

TEST(EnvironmentManager, DeviceKilledMidActionFailsItAndLaterActionsFast) {
    const std::string pidfile = temp_file("pid", "");
    EventLog events;
    EnvironmentManager em(quick_config(), nullptr, nullptr, std::ref(events));
    ASSERT_TRUE(em.start_device(spec("victim", kSimulator + " delay_ms=3000 pidfile=" + pidfile)));
    EXPECT_TRUE(events.has("victim started"));
    EXPECT_TRUE(events.has("victim connected"));
    auto pending = std::async(std::launch::async, [&] { return em.execute(order("victim", "look(1)")); });
    std::this_thread::sleep_for(300ms);
    pid_t pid = 0;
    std::ifstream(pidfile) >> pid;
    ASSERT_GT(pid, 0);
    const auto killed_at = Clock::now();
    ASSERT_EQ(::kill(pid, SIGKILL), 0);
    ASSERT_EQ(pending.wait_for(2s), std::future_status::ready);
    EXPECT_TRUE(pending.get().failed());
    EXPECT_LT(elapsed_ms(killed_at), 1000);
    EXPECT_TRUE(events.has("victim died"));
    EXPECT_FALSE(em.device_alive("victim"));
    const auto start = Clock::now();
    EXPECT_TRUE(em.execute(order("victim", "look(2)")).failed());
    EXPECT_LT(elapsed_ms(start), 50);
    std::remove(pidfile.c_str());
}

TEST(EnvironmentManager, ExogenousCodesGoToTheSinkWithTheDeviceName) {
    const std::string script = temp_file("exog", "@0 on(3)\n@1 heat\n");
    CollectingSink sink;
    EnvironmentManager em(quick_config(), nullptr, &sink);
    ASSERT_TRUE(em.start_device(spec("building", kSimulator + " script=" + script)));
    auto first = sink.wait_for(1);
    ASSERT_EQ(first.size(), 1u);
    EXPECT_EQ(first[0].text, "on(3)");
    EXPECT_EQ(first[0].source, "building");
    EXPECT_EQ(first[0].kind, ExogEvent::Kind::device_code);
    em.execute(order("building", "up", false));
    auto both = sink.wait_for(2);
    ASSERT_EQ(both.size(), 2u);
    EXPECT_EQ(both[1].text, "heat");
    std::remove(script.c_str());
}

TEST(EnvironmentManager, SeveralDevicesAtOnce) {
    CollectingSink sink;
    EnvironmentManager em(quick_config(), nullptr, &sink);
    ASSERT_TRUE(em.start_device(spec("sim", kSimulator + " default=1")));
    ASSERT_TRUE(em.start_device(spec("elevator", kElevator + " floors=6 lit=3 calls=50:5")));
    ASSERT_TRUE(em.start_device(spec("jsim", kSimulator + " --json name=jsim default=2")));
    EXPECT_EQ(em.execute(order("elevator", "look(3)")).outcome, "on");
    EXPECT_EQ(em.execute(order("elevator", "look(4)")).outcome, "off");
    EXPECT_EQ(em.execute(order("sim", "look(4)")).outcome, "1");
    EXPECT_EQ(em.execute(order("jsim", "look(4)")).outcome, "2");
    const auto calls = sink.wait_for(1);
    ASSERT_EQ(calls.size(), 1u);
    EXPECT_EQ(calls[0].text, "on(5)");
    EXPECT_EQ(calls[0].source, "elevator");
    EXPECT_EQ(em.execute(order("elevator", "look(5)")).outcome, "on");
    // Concurrent orders to different devices are each answered correctly.
    auto a = std::async(std::launch::async, [&] { return em.execute(order("elevator", "look(3)")); });
    auto b = std::async(std::launch::async, [&] { return em.execute(order("sim", "look(1)")); });
    EXPECT_EQ(a.get().outcome, "on");
    EXPECT_EQ(b.get().outcome, "1");
    EXPECT_EQ(em.device_names().size(), 3u);
}

TEST(EnvironmentManager, DeviceExitingBeforeConnectingIsDead) {
    EventLog events;
    EnvironmentManager em(quick_config(), nullptr, nullptr, std::ref(events));
    const auto start = Clock::now();
    EXPECT_FALSE(em.start_device(spec("broken", "exit 3")));
    EXPECT_LT(elapsed_ms(start), 1500);
    EXPECT_TRUE(events.has("broken died"));
    EXPECT_TRUE(em.execute(order("broken", "x")).failed());
}

TEST(EnvironmentManager, DeviceNeverConnectingTimesOut) {
    EnvironmentManagerConfig config = quick_config();
    config.connect_timeout = 300ms;
    config.terminate_grace = 200ms;
    EnvironmentManager em(config, nullptr, nullptr);
    const auto start = Clock::now();
    EXPECT_FALSE(em.start_device(spec("mute", "sleep 30", DeviceSpec::AddressArgs::none)));
    EXPECT_LT(elapsed_ms(start), 1500);
}

TEST(EnvironmentManager, ShutdownTerminatesDevicesAndReapsThem) {
    const std::string pidfile = temp_file("pid", "");
    EventLog events;
    {
        EnvironmentManager em(quick_config(), nullptr, nullptr, std::ref(events));
        ASSERT_TRUE(em.start_device(spec("sim", kSimulator + " pidfile=" + pidfile)));
        const auto start = Clock::now();
        em.shutdown();
        EXPECT_LT(elapsed_ms(start), 1000);  // the device left on `terminate`, no kill needed
        EXPECT_TRUE(events.has("sim terminated"));
        EXPECT_FALSE(em.start_device(spec("late", kSimulator)));
    }
    pid_t pid = 0;
    std::ifstream(pidfile) >> pid;
    ASSERT_GT(pid, 0);
    EXPECT_EQ(::kill(pid, 0), -1);  // gone and reaped: no zombie left
    std::remove(pidfile.c_str());
}

TEST(EnvironmentManager, LegacyPrologDeviceManagerUnchanged) {
    EnvironmentManagerConfig config = quick_config();
    config.action_timeout = 1500ms;
    CollectingSink sink;
    EnvironmentManager em(config, nullptr, &sink);
    ASSERT_TRUE(em.start_device(spec("legacy", "swipl " + kDevices + "/legacy_device.pl")));
    EXPECT_EQ(em.execute(order("legacy", "look(1)")).outcome, "on");
    EXPECT_EQ(em.execute(order("legacy", "look(2)")).outcome, "off");
    // It writes unquoted: `Hi there` comes back as two words, one bad frame;
    // that action gets no outcome, and the connection stays healthy.
    EXPECT_TRUE(em.execute(order("legacy", "say('Hi there')")).failed());
    EXPECT_EQ(em.execute(order("legacy", "say(done)")).outcome, "done");
    // Of its two exogenous reports, `Hello World` is refused, on(7) arrives.
    const auto exog = sink.wait_for(1);
    ASSERT_EQ(exog.size(), 1u);
    EXPECT_EQ(exog[0].text, "on(7)");
    EXPECT_TRUE(em.device_alive("legacy"));
}

TEST(EnvironmentManager, ModernPrologDeviceManagerUnchanged) {
    CollectingSink sink;
    EnvironmentManager em(quick_config(), nullptr, &sink);
    ASSERT_TRUE(em.start_device(spec("modern", "swipl " + kDevices + "/modern_device.pl",
                                     DeviceSpec::AddressArgs::modern, wire::Framing::modern_term)));
    EXPECT_EQ(em.execute(order("modern", "look(3)")).outcome, "1");
    EXPECT_EQ(em.execute(order("modern", "look(1)")).outcome, "0");
    EXPECT_EQ(em.execute(order("modern", "say('Hi there')")).outcome, "'Hi there'");
    const auto exog = sink.wait_for(1);
    ASSERT_EQ(exog.size(), 1u);
    EXPECT_EQ(exog[0].text, "on(3)");
}

TEST(EnvironmentManager, OversizeFrameClosesTheConnectionAndKillsTheDevice) {
    EnvironmentManagerConfig config = quick_config();
    config.limits.max_frame_bytes = 256;
    EventLog events;
    EnvironmentManager em(config, nullptr, nullptr, std::ref(events));
    const std::string big(400, 'x');
    ASSERT_TRUE(em.start_device(spec("big", kSimulator + " default=" + big)));
    EXPECT_TRUE(em.execute(order("big", "look(1)")).failed());
    EXPECT_TRUE(events.has("big died"));
}

TEST(EnvironmentManager, DeviceStartedElsewhereIsNotTaken) {
    // Not started by the EM, no secret: the port does not even listen, and
    // the device gives up; nothing by its name exists.
    EventLog events;
    EnvironmentManager em(quick_config(), nullptr, nullptr, std::ref(events));
    const std::string port = std::to_string(em.port());
    auto visitor = DeviceProcess::spawn(kSimulator + " --json name=visitor default=v port=" + port, false);
    EXPECT_TRUE(visitor->wait_exit(3000ms));
    EXPECT_FALSE(em.device_alive("visitor"));
    EXPECT_FALSE(events.has("visitor connected"));
    EXPECT_TRUE(em.execute(order("visitor", "look(1)")).failed());
}

TEST(EnvironmentManager, LaunchCallbackStartsADeviceWithoutCommand) {
    EnvironmentManager em(quick_config(), nullptr, nullptr);
    std::unique_ptr<DeviceProcess> process;
    const DeviceSpec launched = spec("launched", "", DeviceSpec::AddressArgs::none, wire::Framing::modern_term);
    EXPECT_TRUE(em.start_device(launched, [&] {
        process = DeviceProcess::spawn(kSimulator + " default=l --port " + std::to_string(em.port()), false);
        return true;
    }));
    EXPECT_EQ(em.execute(order("launched", "look(1)")).outcome, "l");
    const auto start = Clock::now();
    EXPECT_FALSE(em.start_device(spec("refused", ""), [] { return false; }));
    EXPECT_LT(elapsed_ms(start), 100);
}

TEST(EnvironmentManager, SimulatorReportsLinesFromItsStdinAsExogenous) {
    CollectingSink sink;
    EnvironmentManager em(quick_config(), nullptr, &sink);
    ASSERT_TRUE(em.start_device(spec("typed", "printf 'on(3).\\n\\nheat\\n' | " + kSimulator)));
    const auto events = sink.wait_for(2);
    ASSERT_EQ(events.size(), 2u);
    EXPECT_EQ(events[0].text, "on(3)");
    EXPECT_EQ(events[1].text, "heat");
}

TEST(EnvironmentManager, ElevatorRandomEventsRepeatWithTheSeed) {
    auto run = [](const std::string& seed) {
        CollectingSink sink;
        EnvironmentManager em(quick_config(), nullptr, &sink);
        EXPECT_TRUE(em.start_device(spec("elevator", kElevator + " floors=20 random_ms=5 seed=" + seed)));
        std::vector<std::string> codes;
        for (const auto& e : sink.wait_for(6)) codes.push_back(e.text);
        codes.resize(std::min<std::size_t>(codes.size(), 6));
        return codes;
    };
    const auto first = run("7");
    EXPECT_EQ(first.size(), 6u);
    EXPECT_EQ(run("7"), first);
    EXPECT_NE(run("8"), first);
}

TEST(DeviceSpec, CommandLines) {
    EXPECT_EQ(device_command_line(spec("a", "dev"), "127.0.0.1", 80), "dev host=127.0.0.1 port=80");
    EXPECT_EQ(device_command_line(spec("a", "dev", DeviceSpec::AddressArgs::modern), "h", 80),
              "dev --host h --port 80");
    EXPECT_EQ(device_command_line(spec("a", "dev -p {port} -h {host}"), "h", 80), "dev -p 80 -h h");
    EXPECT_EQ(device_command_line(spec("a", "dev x", DeviceSpec::AddressArgs::none), "h", 80), "dev x");
}

TEST(EnvironmentManager, DeadDeviceCanBeStartedAgain) {
    const std::string pidfile = temp_file("pid", "");
    EnvironmentManager em(quick_config(), nullptr, nullptr);
    ASSERT_TRUE(em.start_device(spec("phoenix", kSimulator + " default=1 pidfile=" + pidfile)));
    pid_t pid = 0;
    std::ifstream(pidfile) >> pid;
    ASSERT_GT(pid, 0);
    ::kill(pid, SIGKILL);
    const auto start = Clock::now();
    while (em.device_alive("phoenix") && elapsed_ms(start) < 3000) std::this_thread::sleep_for(10ms);
    EXPECT_TRUE(em.execute(order("phoenix", "look(1)")).failed());
    ASSERT_TRUE(em.start_device(spec("phoenix", kSimulator + " default=2")));
    EXPECT_EQ(em.execute(order("phoenix", "look(1)")).outcome, "2");
    std::remove(pidfile.c_str());
}
