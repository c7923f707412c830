// Who may talk on the device port: only the devices the EM starts. Real
// sockets (a raw client plays the impostor), real device processes.
#include <gtest/gtest.h>

#include <arpa/inet.h>
#include <dirent.h>
#include <netinet/in.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdio>
#include <fstream>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "../exog/test_client.hpp"
#include "wire/accept_backoff.hpp"
#include "em/device_process.hpp"
#include "em/environment_manager.hpp"

using namespace indigologd::em;
namespace wire = indigologd::wire;
using namespace std::chrono_literals;
using indigologd::test::TestClient;
using Clock = std::chrono::steady_clock;

namespace {

const std::string kSimulator = std::string(TEST_BINARY_DIR) + "/indigolog-simulator";

class Sink : public ExogSink {
public:
    void push(ExogEvent event) override {
        std::lock_guard<std::mutex> lock(mutex_);
        codes_.push_back(event.source + ":" + event.text);
        changed_.notify_all();
    }
    std::vector<std::string> codes() {
        std::lock_guard<std::mutex> lock(mutex_);
        return codes_;
    }
    bool wait_for(std::size_t n, std::chrono::milliseconds limit = 3000ms) {
        std::unique_lock<std::mutex> lock(mutex_);
        return changed_.wait_for(lock, limit, [&] { return codes_.size() >= n; });
    }

private:
    std::mutex mutex_;
    std::condition_variable changed_;
    std::vector<std::string> codes_;
};

EnvironmentManagerConfig config() {
    EnvironmentManagerConfig c;
    c.action_timeout = 3000ms;
    c.connect_timeout = 3000ms;
    c.terminate_grace = 500ms;
    return c;
}

DeviceSpec spec(const std::string& name, const std::string& command, const std::string& token = {}) {
    DeviceSpec s;
    s.name = name;
    s.command = command;
    s.address_args = command.empty() ? DeviceSpec::AddressArgs::none : DeviceSpec::AddressArgs::legacy;
    s.token = token;
    return s;
}

ActionOrder order(const std::string& device, const std::string& code) { return ActionOrder{device, code, code, true}; }

// Whether a TCP connection to the port is taken at all.
bool port_accepts(unsigned short port) {
    try {
        TestClient probe(port);
        return true;
    } catch (const std::exception&) {
        return false;
    }
}

long elapsed_ms(Clock::time_point since) {
    return std::chrono::duration_cast<std::chrono::milliseconds>(Clock::now() - since).count();
}

std::string temp_path(const std::string& stem) {
    return "/tmp/device_port_test_" + std::to_string(::getpid()) + "_" + stem;
}

int open_descriptors() {
    int n = 0;
    if (DIR* dir = ::opendir("/proc/self/fd")) {
        while (::readdir(dir)) ++n;
        ::closedir(dir);
        n -= 3;  // ".", "..", and the directory's own descriptor
    }
    return n;
}

std::size_t count(const std::string& text, const std::string& what) {
    std::size_t n = 0;
    for (auto at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
    return n;
}

}  // namespace

TEST(DevicePort, NoDeviceNoListeningSocket) {
    Sink sink;
    EnvironmentManager em(config(), nullptr, &sink);
    ASSERT_GT(em.port(), 0);  // reserved for devices' command lines
    EXPECT_FALSE(em.listening());
    EXPECT_FALSE(port_accepts(em.port()));
    EXPECT_TRUE(sink.codes().empty());
}

TEST(DevicePort, ListensOnlyWhileADeviceStarts) {
    EnvironmentManager em(config(), nullptr, nullptr);
    bool listening_in_window = false;
    ASSERT_TRUE(em.start_device(spec("sim", kSimulator + " default=1")));
    EXPECT_FALSE(em.listening());
    EXPECT_FALSE(port_accepts(em.port()));
    // The launch callback runs inside the start window.
    std::unique_ptr<DeviceProcess> process;
    ASSERT_TRUE(em.start_device(spec("late", "", "late-secret"), [&] {
        listening_in_window = em.listening();
        process = DeviceProcess::spawn(kSimulator + " name=late default=2 port=" + std::to_string(em.port()), false,
                                       "late-secret");
        return true;
    }));
    EXPECT_TRUE(listening_in_window);
    EXPECT_FALSE(em.listening());
    EXPECT_EQ(em.execute(order("sim", "look(1)")).outcome, "1");
    EXPECT_EQ(em.execute(order("late", "look(1)")).outcome, "2");
}

TEST(DevicePort, SpawnedSdkDeviceShowsItsSecretInJson) {
    EnvironmentManager em(config(), nullptr, nullptr);
    // Bound by its hello (JSON), not only by order: the outcome comes back.
    ASSERT_TRUE(em.start_device(spec("sim", kSimulator + " default=7")));
    EXPECT_EQ(em.execute(order("sim", "look(1)")).outcome, "7");
}

TEST(DevicePort, ImpostorHelloWithoutSecretInTheStartWindowIsRefused) {
    Sink sink;
    EnvironmentManager em(config(), nullptr, &sink);
    std::unique_ptr<TestClient> impostor;
    std::unique_ptr<DeviceProcess> process;
    ASSERT_TRUE(em.start_device(spec("lamp", "", "s3cret"), [&] {
        // The impostor is first on the port, and says hello as the device.
        impostor = std::make_unique<TestClient>(em.port());
        impostor->send("{\"type\":\"hello\",\"device\":\"lamp\"}\n{\"type\":\"exog\",\"code\":\"on(3)\"}\n");
        std::this_thread::sleep_for(100ms);
        process = DeviceProcess::spawn(kSimulator + " name=lamp default=real port=" + std::to_string(em.port()),
                                       false, "s3cret");
        return true;
    }));
    EXPECT_TRUE(impostor->closed_by_peer(2s));
    EXPECT_EQ(em.execute(order("lamp", "look(1)")).outcome, "real");
    EXPECT_TRUE(sink.codes().empty());
}

TEST(DevicePort, WrongSecretIsRefusedAndItsDeviceStillConnects) {
    Sink sink;
    EnvironmentManager em(config(), nullptr, &sink);
    std::unique_ptr<TestClient> impostor;
    std::unique_ptr<DeviceProcess> process;
    ASSERT_TRUE(em.start_device(spec("lamp", "", "right"), [&] {
        impostor = std::make_unique<TestClient>(em.port());
        impostor->send("{\"type\":\"hello\",\"device\":\"lamp\",\"token\":\"wrong\"}\n");
        std::this_thread::sleep_for(100ms);
        process = DeviceProcess::spawn(kSimulator + " name=lamp default=ok port=" + std::to_string(em.port()),
                                       false, "right");
        return true;
    }));
    EXPECT_TRUE(impostor->closed_by_peer(2s));
    EXPECT_EQ(em.execute(order("lamp", "look(1)")).outcome, "ok");
}

TEST(DevicePort, JsonEventBeforeTheHelloIsNeverAnEvent) {
    Sink sink;
    EnvironmentManager em(config(), nullptr, &sink);
    std::unique_ptr<TestClient> impostor;
    EXPECT_FALSE(em.start_device(spec("lamp", "", "right"), [&] {
        impostor = std::make_unique<TestClient>(em.port());
        impostor->send("{\"type\":\"exog\",\"code\":\"on(3)\"}\n{\"type\":\"sensing\",\"n\":1,\"outcome\":\"x\"}\n");
        return true;
    }));
    EXPECT_TRUE(impostor->closed_by_peer(2s));
    EXPECT_TRUE(sink.codes().empty());
    EXPECT_TRUE(em.execute(order("lamp", "look(1)")).failed());
}

TEST(DevicePort, SecondLegacyConnectionBeyondTheCountIsRefused) {
    Sink sink;
    EnvironmentManager em(config(), nullptr, &sink);
    std::unique_ptr<TestClient> device, extra;
    ASSERT_TRUE(em.start_device(spec("old", ""), [&] {
        device = std::make_unique<TestClient>(em.port());  // a silent 2002-2015 device: bound by order
        std::this_thread::sleep_for(20ms);
        extra = std::make_unique<TestClient>(em.port());
        extra->send("[old,[exog_action,on(9)]].\n");
        return true;
    }));
    EXPECT_TRUE(extra->closed_by_peer(2s));
    EXPECT_FALSE(port_accepts(em.port()));
    std::optional<ActionOutcome> outcome;
    std::thread executor([&] { outcome = em.execute(order("old", "look(1)")); });
    const auto line = device->read_line(2s);
    ASSERT_TRUE(line.has_value());
    EXPECT_NE(line->find("execute"), std::string::npos) << *line;
    device->send("[old,[sensing,1,yes]].\n");
    executor.join();  // bounded by the action timeout
    ASSERT_TRUE(outcome.has_value());
    EXPECT_EQ(outcome->outcome, "yes");
    EXPECT_TRUE(sink.codes().empty());
}

TEST(DevicePort, LegacyImpostorInTheWindowIsNotTakenForTheSpawnedDevice) {
    // The device started speaks the 2002-2015 framing (no secret), but is
    // slow to connect; a stranger connects first, silent as a legacy device.
    Sink sink;
    EnvironmentManagerConfig c = config();
    EnvironmentManager em(c, nullptr, &sink);
    bool started = false;
    std::thread starter([&] {
        started = em.start_device(spec("old", "sleep 0.6; exec " + kSimulator + " framing=legacy default=real"));
    });
    const auto t0 = Clock::now();
    while (!em.listening() && elapsed_ms(t0) < 3000) std::this_thread::sleep_for(5ms);
    ASSERT_TRUE(em.listening());
    TestClient impostor(em.port());
    starter.join();  // bounded by the connect timeout
    EXPECT_TRUE(started);
    EXPECT_TRUE(impostor.closed_by_peer(2s));
    EXPECT_EQ(em.execute(order("old", "look(1)")).outcome, "real");
    EXPECT_TRUE(sink.codes().empty());
}

TEST(DevicePort, LegacyImpostorBeforeTheForkIsNotTakenForTheSpawnedDevice) {
    // A stranger that connects the moment the port listens, before the EM
    // has forked the device (the fork comes after the listen): there is no
    // process of the device yet, so the connection cannot be its own. It
    // used to be bound by start order (the process was not known yet).
    // Whether the stranger beats the fork is up to the scheduler: several
    // starts, each of which must keep the stranger out.
    for (int round = 0; round < 6; ++round) {
        SCOPED_TRACE("round " + std::to_string(round));
        Sink sink;
        EnvironmentManager em(config(), nullptr, &sink);
        std::atomic<bool> stop{false};
        std::unique_ptr<TestClient> impostor;
        std::thread stranger([&] {
            const auto t0 = Clock::now();
            while (!stop && elapsed_ms(t0) < 3000) {
                try {
                    impostor = std::make_unique<TestClient>(em.port());
                    return;
                } catch (const std::exception&) {
                }
            }
        });
        const bool started =
            em.start_device(spec("old", "sleep 0.2; exec " + kSimulator + " framing=legacy default=real"));
        stop = true;
        stranger.join();
        EXPECT_TRUE(started);
        ASSERT_TRUE(impostor != nullptr);
        EXPECT_TRUE(impostor->closed_by_peer(2s));
        EXPECT_EQ(em.execute(order("old", "look(1)")).outcome, "real");
        EXPECT_TRUE(sink.codes().empty());
    }
}

TEST(DevicePort, SpawnedLegacyDeviceIsTakenWithoutWaiting) {
    EnvironmentManager em(config(), nullptr, nullptr);
    ASSERT_TRUE(em.start_device(spec("old", kSimulator + " framing=legacy default=1")));
    EXPECT_EQ(em.execute(order("old", "look(1)")).outcome, "1");
}

TEST(DevicePort, DeadDeviceNameIsNeverTakenOver) {
    const std::string pidfile = temp_path("pid");
    Sink sink;
    EnvironmentManager em(config(), nullptr, &sink);
    ASSERT_TRUE(em.start_device(spec("victim", kSimulator + " default=1 pidfile=" + pidfile)));
    pid_t pid = 0;
    std::ifstream(pidfile) >> pid;
    ASSERT_GT(pid, 0);
    ::kill(pid, SIGKILL);
    const auto start = Clock::now();
    while (em.device_alive("victim") && elapsed_ms(start) < 3000) std::this_thread::sleep_for(10ms);
    ASSERT_FALSE(em.device_alive("victim"));
    // Closed port after the start: nobody can even connect.
    EXPECT_FALSE(port_accepts(em.port()));
    // In another device's start window, a newcomer says hello as the dead one.
    std::unique_ptr<TestClient> newcomer;
    std::unique_ptr<DeviceProcess> other;
    ASSERT_TRUE(em.start_device(spec("other", "", "other-secret"), [&] {
        newcomer = std::make_unique<TestClient>(em.port());
        newcomer->send("{\"type\":\"hello\",\"device\":\"victim\"}\n{\"type\":\"exog\",\"code\":\"on(3)\"}\n");
        std::this_thread::sleep_for(100ms);
        other = DeviceProcess::spawn(kSimulator + " name=other default=2 port=" + std::to_string(em.port()), false,
                                     "other-secret");
        return true;
    }));
    EXPECT_TRUE(newcomer->closed_by_peer(2s));
    EXPECT_FALSE(em.device_alive("victim"));
    EXPECT_TRUE(em.execute(order("victim", "look(1)")).failed());
    EXPECT_EQ(em.execute(order("other", "look(1)")).outcome, "2");
    EXPECT_TRUE(sink.codes().empty());
    std::remove(pidfile.c_str());
}

TEST(DevicePort, CancelReleasesAnActionADeviceNeverAnswers) {
    EnvironmentManagerConfig c = config();
    c.action_timeout = 0ms;  // wait for as long as the device lives
    EnvironmentManager em(c, nullptr, nullptr);
    std::unique_ptr<TestClient> mute;
    ASSERT_TRUE(em.start_device(spec("mute", ""), [&] {
        mute = std::make_unique<TestClient>(em.port());
        return true;
    }));
    std::optional<ActionOutcome> outcome;
    std::thread executor([&] { outcome = em.execute(order("mute", "look(1)")); });
    ASSERT_TRUE(mute->read_line(2s).has_value());  // the order is out; no answer comes
    const auto cancelled_at = Clock::now();
    em.cancel_pending();
    // Bounded: if cancel does not release it, closing the device does.
    std::thread guard([&] {
        std::this_thread::sleep_for(3s);
        mute->shutdown_both();
    });
    executor.join();
    EXPECT_LT(elapsed_ms(cancelled_at), 1000);
    ASSERT_TRUE(outcome.has_value());
    EXPECT_TRUE(outcome->failed());
    EXPECT_TRUE(em.execute(order("mute", "look(2)")).failed());  // and at once from now on
    guard.join();
}

TEST(DevicePort, DevicesDieWithTheProcessThatStartedThem) {
    // A child that starts a device and is then SIGKILLed, as the daemon
    // might be: its device must not stay behind as an orphan.
    const std::string pidfile = temp_path("orphan_pid");
    std::remove(pidfile.c_str());
    const pid_t parent = ::fork();
    ASSERT_GE(parent, 0);
    if (parent == 0) {
        auto device = DeviceProcess::spawn("echo $$ > " + pidfile + "; exec sleep 60", false);
        ::pause();
        _exit(0);
    }
    pid_t device = 0;
    for (int i = 0; i < 300 && device == 0; ++i) {
        std::ifstream(pidfile) >> device;
        if (device == 0) std::this_thread::sleep_for(10ms);
    }
    ASSERT_GT(device, 0);
    ASSERT_EQ(::kill(device, 0), 0);
    ::kill(parent, SIGKILL);
    ::waitpid(parent, nullptr, 0);
    const auto start = Clock::now();
    while (::kill(device, 0) == 0 && elapsed_ms(start) < 3000) std::this_thread::sleep_for(20ms);
    EXPECT_NE(::kill(device, 0), 0) << "device " << device << " outlived the process that started it";
    ::kill(device, SIGKILL);
    std::remove(pidfile.c_str());
}

TEST(DevicePort, SecretIsInTheEnvironmentNotOnTheCommandLine) {
    const std::string out = temp_path("env");
    auto process = DeviceProcess::spawn("printf '%s|%s' \"$INDIGOLOGD_DEVICE_TOKEN\" \"$0 $*\" > " + out, false,
                                        "hidden-secret");
    ASSERT_TRUE(process->wait_exit(3000ms));
    std::string text;
    std::getline(std::ifstream(out), text);
    EXPECT_EQ(text.substr(0, text.find('|')), "hidden-secret");
    EXPECT_EQ(text.find("hidden-secret", text.find('|')), std::string::npos);
    std::remove(out.c_str());
}

TEST(DevicePort, AcceptBacksOffOutOfDescriptors) {
    EnvironmentManager em(config(), nullptr, nullptr);
    rlimit saved{};
    ASSERT_EQ(::getrlimit(RLIMIT_NOFILE, &saved), 0);
    testing::internal::CaptureStderr();
    pid_t clients = -1;
    const unsigned short port = em.port();
    const bool started = em.start_device(spec("lamp", ""), [&] {
        // Room for one accepted connection, none for the next ones.
        rlimit low = saved;
        low.rlim_cur = static_cast<rlim_t>(open_descriptors() + 1);
        ::setrlimit(RLIMIT_NOFILE, &low);
        clients = ::fork();
        if (clients == 0) {
            ::setrlimit(RLIMIT_NOFILE, &saved);
            sockaddr_in address{};
            address.sin_family = AF_INET;
            address.sin_port = htons(port);
            address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
            for (int i = 0; i < 3; ++i) {
                const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
                ::connect(fd, reinterpret_cast<sockaddr*>(&address), sizeof address);
            }
            ::sleep(30);  // killed by the test
            _exit(0);
        }
        std::this_thread::sleep_for(1500ms);
        ::setrlimit(RLIMIT_NOFILE, &saved);
        std::this_thread::sleep_for(1200ms);  // the next retry comes within the 1 s ceiling
        return clients > 0;
    });
    ::setrlimit(RLIMIT_NOFILE, &saved);
    std::this_thread::sleep_for(200ms);
    const std::string log = testing::internal::GetCapturedStderr();
    if (clients > 0) {
        ::kill(clients, SIGKILL);
        ::waitpid(clients, nullptr, 0);
    }
    EXPECT_TRUE(started);
    const std::size_t failures = count(log, "device port: accept failed");
    EXPECT_GE(failures, 1u) << log;
    EXPECT_LE(failures, 3u) << log;  // not one line per try
    EXPECT_NE(log.find("device port: accepting again after"), std::string::npos) << log;
    // All three got in at last; the two beyond the one device are refused
    // at the end of its window.
    EXPECT_EQ(count(log, "refused: no device is starting any more"), 2u) << log;
    EXPECT_FALSE(em.listening());
}

TEST(AcceptBackoff, DoublesToTheCeilingAndLogsRarely) {
    wire::AcceptBackoff backoff(50ms, 1000ms, 10000ms);
    const auto t0 = Clock::now();
    std::vector<long> delays;
    int logged = 0;
    for (int i = 0; i < 1000; ++i) {
        const auto retry = backoff.failed(t0 + std::chrono::milliseconds(i));
        delays.push_back(retry.delay.count());
        logged += retry.log;
    }
    EXPECT_EQ(delays[0], 50);
    EXPECT_EQ(delays[1], 100);
    EXPECT_EQ(delays[4], 800);
    EXPECT_EQ(delays[5], 1000);
    EXPECT_EQ(delays.back(), 1000);
    EXPECT_EQ(logged, 1);
    const auto later = backoff.failed(t0 + 20s);
    EXPECT_TRUE(later.log);
    EXPECT_EQ(later.unlogged, 999);
    EXPECT_EQ(backoff.succeeded(), 1001);
    EXPECT_EQ(backoff.failed(t0 + 21s).delay.count(), 50);
}
