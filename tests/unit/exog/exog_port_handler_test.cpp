// The daemon's port handler behind a real server socket: Prolog reads the
// lines (on the server's thread, with an engine of its own), accepted events
// reach the sink in order, system requests reach the cycle.
#include "cycle/exog_port_handler.hpp"
#include "exog/exog_server.hpp"
#include "prolog/runtime.hpp"

#include "test_client.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <atomic>
#include <cstdio>
#include <fstream>
#include <map>
#include <mutex>
#include <random>
#include <thread>

namespace indigologd::cycle {
namespace {

using namespace std::chrono_literals;
using indigologd::test::TestClient;

class RecordingSink : public em::ExogSink {
public:
    void push(em::ExogEvent event) override {
        std::lock_guard<std::mutex> lock(mutex_);
        events_.push_back(std::move(event));
    }
    bool offer(em::ExogEvent event) override {
        if (ended) return false;
        push(std::move(event));
        return true;
    }
    bool closed() const override { return ended; }
    std::atomic<bool> ended{false};  // the run has ended
    std::vector<em::ExogEvent> events() const {
        std::lock_guard<std::mutex> lock(mutex_);
        return events_;
    }

private:
    mutable std::mutex mutex_;
    std::vector<em::ExogEvent> events_;
};

class FakeControl : public CycleControl {
public:
    void pause() override { paused = true; }
    void resume() override { paused = false; }
    CycleStatus status() const override {
        CycleStatus s;
        s.history_length = 12;
        s.last_actions = {"up", "on(3)"};
        s.pending_events = 2;
        s.computing_step = true;
        s.paused = paused;
        return s;
    }
    std::atomic<bool> paused{false};
};

// Prolog once per process, with a tiny domain in user.
class PrologDomain : public ::testing::Environment {
public:
    void SetUp() override {
        prolog::Runtime::initialize("unit_exog");
        const std::string path = std::string(TEST_BINARY_DIR) + "/exog_port_handler_domain_" + std::to_string(::getpid()) + ".pl";  // one per test process: ctest runs them side by side
        std::ofstream(path) << "exog_action(on(N)) :- integer(N).\n"
                               "exog_action(heat).\n"
                               "exog_action(e(_)).\n"
                               "fly(me) :- halt(7).\n";  // would end the test if ever called
        prolog::Runtime::load_user_files({path});
        std::remove(path.c_str());
    }
};
const auto* const g_domain = ::testing::AddGlobalTestEnvironment(new PrologDomain);

class ExogPortHandlerTest : public ::testing::Test {
protected:
    void SetUp() override {
        server_ = std::make_unique<exog::ExogServer>(exog::ExogServerConfig{}, handler_);
        server_->start();
    }
    void TearDown() override { server_->stop(); }

    RecordingSink sink_;
    FakeControl control_;
    ExogPortHandler handler_{sink_, control_, prolog::Runtime::prolog_dir()};
    std::unique_ptr<exog::ExogServer> server_;
};

TEST_F(ExogPortHandlerTest, AcceptedActionIsQueuedWithItsArrival) {
    TestClient client(server_->port());
    const auto before = std::chrono::steady_clock::now();
    ASSERT_TRUE(client.send("on( 3 ).\n"));
    EXPECT_EQ(client.read_line(), "ok on(3)");
    const auto events = sink_.events();
    ASSERT_EQ(events.size(), 1u);
    EXPECT_EQ(events[0].text, "on(3)");
    EXPECT_EQ(events[0].source, "port");
    EXPECT_EQ(events[0].kind, em::ExogEvent::Kind::action);
    EXPECT_GE(events[0].received, before);
    EXPECT_LE(events[0].arrived, std::chrono::system_clock::now());
}

TEST_F(ExogPortHandlerTest, RepliesOfTheProtocolExamples) {
    TestClient client(server_->port());
    ASSERT_TRUE(client.send("on(3).\nheat\nfly(me).\n{\"exog\":\"on(4)\"}\n"));
    EXPECT_EQ(client.read_line(), "ok on(3)");
    EXPECT_EQ(client.read_line(), "ok heat");
    EXPECT_EQ(client.read_line(), "error not an exogenous action: fly(me)");
    EXPECT_EQ(client.read_line(), "ok on(4)");
    EXPECT_EQ(sink_.events().size(), 3u);
}

TEST_F(ExogPortHandlerTest, BadLinesAreAnsweredAndNothingIsQueued) {
    TestClient client(server_->port());
    ASSERT_TRUE(client.send("on(X)\n'unterminated\non(1). on(2).\n\n" + std::string(3000, '(') +
                            "\n\xff\xfe\nX = f(X)\n"));
    EXPECT_EQ(client.read_line(), "error variables are not accepted: X");
    EXPECT_EQ(client.read_line().value_or("").rfind("error Syntax error", 0), 0u);
    EXPECT_EQ(client.read_line(), "error one term per line: text after the term");
    EXPECT_EQ(client.read_line(), "error empty line");
    EXPECT_EQ(client.read_line(), "error term nested too deep (more than 256)");
    EXPECT_EQ(client.read_line(), "error line is not valid UTF-8");
    EXPECT_EQ(client.read_line(), "error variables are not accepted: X");
    EXPECT_TRUE(sink_.events().empty());
    ASSERT_TRUE(client.send("heat\n"));
    EXPECT_EQ(client.read_line(), "ok heat");
}

// Random bytes (mostly not UTF-8, refused before Prolog) and random term-ish
// ASCII (read by Prolog): every line gets one reply, and the connection goes on.
TEST_F(ExogPortHandlerTest, RandomInputIsAnsweredLineByLine) {
    std::mt19937 random(42);
    const std::string termish = "abcXY_019 ().,;:[]{}|'\"\\%/*+-=<>!@#$^&~\t\n";
    for (const bool ascii : {false, true}) {
        std::string bytes;
        int lines = 0;
        for (int i = 0; i < 20000; ++i) {
            const char c = ascii ? termish[random() % termish.size()] : static_cast<char>(random() % 256);
            bytes += c;
            if (c == '\n') ++lines;
        }
        bytes += '\n';
        ++lines;
        TestClient client(server_->port());
        ASSERT_TRUE(client.send(bytes));
        for (int i = 0; i < lines; ++i) {
            const auto reply = client.read_line();
            ASSERT_TRUE(reply.has_value()) << "no reply for line " << i;
            EXPECT_TRUE(reply->rfind("error ", 0) == 0 || reply->rfind("ok ", 0) == 0) << *reply;
        }
        ASSERT_TRUE(client.send("heat\n"));
        EXPECT_EQ(client.read_line(), "ok heat");
    }
}

TEST_F(ExogPortHandlerTest, HaltAbortDebugAreQueuedAsRequests) {
    TestClient client(server_->port());
    ASSERT_TRUE(client.send("halt.\nabort\ndebug.\n"));
    EXPECT_EQ(client.read_line(), "ok halt");
    EXPECT_EQ(client.read_line(), "ok abort");
    EXPECT_EQ(client.read_line(), "ok debug");
    const auto events = sink_.events();
    ASSERT_EQ(events.size(), 3u);
    EXPECT_EQ(events[0].text, "halt");
    EXPECT_EQ(events[1].text, "abort");
    EXPECT_EQ(events[2].text, "debug");
    for (const auto& event : events) EXPECT_EQ(event.kind, em::ExogEvent::Kind::request);
}

TEST_F(ExogPortHandlerTest, AfterTheEndOfTheRunEveryLineIsAnsweredSo) {
    TestClient client(server_->port());
    ASSERT_TRUE(client.send("on(1)\n"));
    EXPECT_EQ(client.read_line(), "ok on(1)");
    sink_.ended = true;
    ASSERT_TRUE(client.send("on(2)\nhalt\npause\nstatus\nfly(me)\n\n"));
    for (int i = 0; i < 6; ++i) EXPECT_EQ(client.read_line(), "error the run has ended");
    EXPECT_EQ(sink_.events().size(), 1u);
    EXPECT_FALSE(control_.paused.load());
}

TEST_F(ExogPortHandlerTest, PauseResumeStatusGoToTheCycle) {
    TestClient client(server_->port());
    ASSERT_TRUE(client.send("pause\nstatus.\nresume.\nstatus\n"));
    EXPECT_EQ(client.read_line(), "ok pause");
    EXPECT_EQ(client.read_line(),
              "ok status history=12 pending=2 computing=true paused=true waiting=false last=[up,on(3)]");
    EXPECT_EQ(client.read_line(), "ok resume");
    EXPECT_EQ(client.read_line(),
              "ok status history=12 pending=2 computing=true paused=false waiting=false last=[up,on(3)]");
    EXPECT_TRUE(sink_.events().empty());
}

TEST_F(ExogPortHandlerTest, ManyEventsFromSeveralConnectionsKeepTheirOrder) {
    constexpr int kConnections = 4;
    constexpr int kEvents = 2500;
    std::vector<std::thread> senders;
    for (int c = 0; c < kConnections; ++c) {
        senders.emplace_back([&, c] {
            TestClient client(server_->port());
            std::string batch;
            for (int i = 0; i < kEvents; ++i) {
                batch += "e(c" + std::to_string(c) + "-" + std::to_string(i) + ")\n";
            }
            client.send(batch);
            for (int i = 0; i < kEvents; ++i)
                if (!client.read_line()) break;  // one timeout fails the test; 2500 would stall it
        });
    }
    for (auto& t : senders) t.join();
    const auto events = sink_.events();
    ASSERT_EQ(events.size(), static_cast<std::size_t>(kConnections * kEvents));
    std::map<std::string, int> next;
    for (const auto& event : events) {
        // e(c1-17)
        const auto dash = event.text.find('-');
        const std::string connection = event.text.substr(2, dash - 2);
        EXPECT_EQ(std::stoi(event.text.substr(dash + 1)), next[connection]++) << event.text;
    }
}

}  // namespace
}  // namespace indigologd::cycle
