#include "exog/exog_server.hpp"

#include "test_client.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <map>
#include <memory>
#include <mutex>
#include <stdexcept>
#include <thread>
#include <vector>

namespace indigologd::exog {
namespace {

using namespace std::chrono_literals;
using indigologd::test::TestClient;

// Replies "ok LINE" and remembers what it saw; "throw" makes it fail.
class RecordingHandler : public ExogLineHandler {
public:
    std::string handle_line(std::string_view line,
                            std::chrono::steady_clock::time_point received) override {
        if (line == "throw") throw std::runtime_error("handler exploded");
        std::lock_guard<std::mutex> lock(mutex_);
        lines_.emplace_back(line);
        received_.push_back(received);
        threads_[std::this_thread::get_id()]++;
        return "ok " + std::string(line);
    }
    std::vector<std::string> lines() const {
        std::lock_guard<std::mutex> lock(mutex_);
        return lines_;
    }
    std::vector<std::chrono::steady_clock::time_point> received() const {
        std::lock_guard<std::mutex> lock(mutex_);
        return received_;
    }
    std::size_t thread_count() const {
        std::lock_guard<std::mutex> lock(mutex_);
        return threads_.size();
    }

private:
    mutable std::mutex mutex_;
    std::vector<std::string> lines_;
    std::vector<std::chrono::steady_clock::time_point> received_;
    std::map<std::thread::id, int> threads_;
};

class ExogServerTest : public ::testing::Test {
protected:
    void start(ExogServerConfig config = {}) {
        config.linger = 500ms;
        server_ = std::make_unique<ExogServer>(config, handler_);
        server_->start();
        ASSERT_NE(server_->port(), 0);
    }
    void TearDown() override {
        if (server_) server_->stop();
    }
    // The server still answers a fresh connection.
    void expect_still_serving() {
        TestClient client(server_->port());
        ASSERT_TRUE(client.send("alive\n"));
        EXPECT_EQ(client.read_line(), "ok alive");
    }
    bool wait_for_connections(std::size_t n) {
        for (int i = 0; i < 200; ++i) {
            if (server_->connection_count() == n) return true;
            std::this_thread::sleep_for(10ms);
        }
        return false;
    }

    RecordingHandler handler_;
    std::unique_ptr<ExogServer> server_;
};

TEST_F(ExogServerTest, BindsLoopbackOnAFreePort) {
    start();
    EXPECT_EQ(server_->config().address, "127.0.0.1");
    expect_still_serving();
}

TEST_F(ExogServerTest, OneReplyPerLineInOrder) {
    start();
    TestClient client(server_->port());
    ASSERT_TRUE(client.send("on(3).\nheat\r\nfly(me).\n"));
    EXPECT_EQ(client.read_line(), "ok on(3).");
    EXPECT_EQ(client.read_line(), "ok heat");
    EXPECT_EQ(client.read_line(), "ok fly(me).");
    EXPECT_EQ(handler_.lines(), (std::vector<std::string>{"on(3).", "heat", "fly(me)."}));
}

TEST_F(ExogServerTest, LastLineWithoutNewlineIsServedAtEndOfInput) {
    start();
    TestClient client(server_->port());
    ASSERT_TRUE(client.send("a\nb"));
    client.shutdown_send();
    EXPECT_EQ(client.read_line(), "ok a");
    EXPECT_EQ(client.read_line(), "ok b");
    EXPECT_TRUE(client.closed_by_peer());
}

TEST_F(ExogServerTest, ReceivedIsStampedWhenTheLineIsRead) {
    start();
    TestClient client(server_->port());
    const auto before = std::chrono::steady_clock::now();
    ASSERT_TRUE(client.send("x\n"));
    ASSERT_EQ(client.read_line(), "ok x");
    const auto after = std::chrono::steady_clock::now();
    ASSERT_EQ(handler_.received().size(), 1u);
    EXPECT_GE(handler_.received()[0], before);
    EXPECT_LE(handler_.received()[0], after);
}

TEST_F(ExogServerTest, JsonLinesAreUnwrapped) {
    start();
    TestClient client(server_->port());
    ASSERT_TRUE(client.send("{\"exog\":\"on(3)\"}\n{\"nope\":1}\n{a}\n"));
    EXPECT_EQ(client.read_line(), "ok on(3)");
    EXPECT_EQ(client.read_line(), "error JSON line must be {\"exog\":\"TERM\"}");
    EXPECT_EQ(client.read_line(), "ok {a}");
    EXPECT_EQ(handler_.lines(), (std::vector<std::string>{"on(3)", "{a}"}));
}

TEST_F(ExogServerTest, BinaryGarbageIsAnsweredAndTheConnectionGoesOn) {
    start();
    TestClient client(server_->port());
    std::string garbage;
    for (int i = 0; i < 256; ++i) {
        if (i != '\n') garbage += static_cast<char>(i);
    }
    ASSERT_TRUE(client.send(garbage + "\n" + std::string("\0\0\0", 3) + "\nafter\n"));
    EXPECT_EQ(client.read_line(), "error line is not valid UTF-8");
    // NUL bytes are valid UTF-8: the handler decides about them.
    EXPECT_EQ(client.read_line(), "ok " + std::string("\0\0\0", 3));
    EXPECT_EQ(client.read_line(), "ok after");
}

TEST_F(ExogServerTest, HandlerFailureCostsOneLine) {
    start();
    TestClient client(server_->port());
    ASSERT_TRUE(client.send("throw\nnext\n"));
    EXPECT_EQ(client.read_line(), "error internal: handler exploded");
    EXPECT_EQ(client.read_line(), "ok next");
}

TEST_F(ExogServerTest, TenMegabyteLineIsRefusedWithoutKillingTheServer) {
    ExogServerConfig config;
    config.max_line_bytes = 4096;
    start(config);
    TestClient client(server_->port());
    ASSERT_TRUE(client.send("before\n"));
    EXPECT_EQ(client.read_line(), "ok before");
    // The server keeps reading (and dropping) while it closes, so the whole
    // 10 MB goes out and the reply is not lost to a reset.
    const std::string huge(10 * 1024 * 1024, 'a');
    EXPECT_TRUE(client.send(huge + "\nafter\n"));
    client.shutdown_send();
    EXPECT_EQ(client.read_line(), "error line too long (more than 4096 bytes)");
    EXPECT_TRUE(client.closed_by_peer());
    EXPECT_EQ(handler_.lines(), (std::vector<std::string>{"before"}));
    expect_still_serving();
}

TEST_F(ExogServerTest, PeerThatKeepsSendingIsClosedAfterTheLinger) {
    ExogServerConfig config;
    config.max_line_bytes = 100;
    start(config);
    TestClient client(server_->port());
    ASSERT_TRUE(client.send(std::string(200, 'a')));
    EXPECT_EQ(client.read_line(), "error line too long (more than 100 bytes)");
    // No shutdown from our side: the server closes on its own.
    EXPECT_TRUE(client.closed_by_peer(3s));
    expect_still_serving();
}

TEST_F(ExogServerTest, TooManyConnectionsAreRefused) {
    ExogServerConfig config;
    config.max_connections = 2;
    start(config);
    TestClient first(server_->port());
    TestClient second(server_->port());
    ASSERT_TRUE(first.send("1\n"));
    ASSERT_TRUE(second.send("2\n"));
    EXPECT_EQ(first.read_line(), "ok 1");
    EXPECT_EQ(second.read_line(), "ok 2");
    TestClient third(server_->port());
    EXPECT_EQ(third.read_line(), "error too many connections (at most 2)");
    EXPECT_TRUE(third.closed_by_peer());
    EXPECT_TRUE(wait_for_connections(2));
    // The first two are unaffected, and a slot freed is a slot again.
    ASSERT_TRUE(first.send("1b\n"));
    EXPECT_EQ(first.read_line(), "ok 1b");
    first.shutdown_send();
    EXPECT_TRUE(first.closed_by_peer());
    EXPECT_TRUE(wait_for_connections(1));
    TestClient fourth(server_->port());
    ASSERT_TRUE(fourth.send("4\n"));
    EXPECT_EQ(fourth.read_line(), "ok 4");
}

TEST_F(ExogServerTest, LineRateOverTheLimitClosesTheConnection) {
    ExogServerConfig config;
    config.lines_per_second = 10;
    config.line_burst = 5;
    start(config);
    TestClient client(server_->port());
    std::string burst;
    for (int i = 0; i < 20; ++i) burst += "e" + std::to_string(i) + "\n";
    ASSERT_TRUE(client.send(burst));
    for (int i = 0; i < 5; ++i) EXPECT_EQ(client.read_line(), "ok e" + std::to_string(i));
    EXPECT_EQ(client.read_line(), "error line rate exceeded (more than 10 lines/s)");
    EXPECT_TRUE(client.closed_by_peer());
    EXPECT_EQ(handler_.lines().size(), 5u);
    expect_still_serving();
}

TEST_F(ExogServerTest, ManyConnectionsAtOnceLoseNothing) {
    constexpr int kConnections = 40;
    constexpr int kLines = 500;
    start();
    std::vector<std::thread> senders;
    std::atomic<int> replies_ok{0};
    for (int c = 0; c < kConnections; ++c) {
        senders.emplace_back([&, c] {
            TestClient client(server_->port());
            std::string batch;
            for (int i = 0; i < kLines; ++i) {
                batch += "c" + std::to_string(c) + "_" + std::to_string(i) + "\n";
            }
            if (!client.send(batch)) return;
            for (int i = 0; i < kLines; ++i) {
                const auto line = client.read_line();
                if (!line) break;  // one timeout fails the test; 500 of them would stall it
                if (line == "ok c" + std::to_string(c) + "_" + std::to_string(i)) ++replies_ok;
            }
        });
    }
    for (auto& t : senders) t.join();
    EXPECT_EQ(replies_ok.load(), kConnections * kLines);
    const auto lines = handler_.lines();
    ASSERT_EQ(lines.size(), static_cast<std::size_t>(kConnections * kLines));
    // Each connection's lines reach the handler in the order they were sent.
    std::map<std::string, int> next;
    for (const auto& line : lines) {
        const auto sep = line.find('_');
        const std::string connection = line.substr(0, sep);
        EXPECT_EQ(std::stoi(line.substr(sep + 1)), next[connection]++) << line;
    }
    EXPECT_EQ(handler_.thread_count(), 1u);  // one server thread, one Prolog engine
}

TEST_F(ExogServerTest, PeerThatDoesNotReadIsPausedNotBuffered) {
    ExogServerConfig config;
    config.max_pending_reply_bytes = 4096;
    config.lines_per_second = 0;  // this test is about replies, not rate
    start(config);
    TestClient client(server_->port());
    // 20 MB each way: more than the kernel's socket buffers can hide.
    constexpr int kLines = 20000;
    const std::string line(1000, 'l');
    std::atomic<bool> sent{false};
    std::thread writer([&] {
        std::string batch;
        for (int i = 0; i < kLines; ++i) batch += line + "\n";
        sent = client.send(batch, 10s);
    });
    // Nobody reads for a while: the server must stop reading, not queue.
    std::this_thread::sleep_for(300ms);
    const auto served_while_blocked = handler_.lines().size();
    EXPECT_LT(served_while_blocked, static_cast<std::size_t>(kLines));
    int replies = 0;
    while (replies < kLines && client.read_line(5s) == "ok " + line) ++replies;
    // A read that timed out leaves the writer blocked on a server that no
    // longer reads: unblock it so that the test fails instead of hanging.
    if (replies < kLines) client.shutdown_both();
    writer.join();
    EXPECT_EQ(replies, kLines);
    EXPECT_TRUE(sent.load());
}

TEST_F(ExogServerTest, IdleConnectionIsToldAndClosed) {
    ExogServerConfig config;
    config.idle_timeout = 300ms;
    start(config);
    TestClient idle(server_->port());
    const auto line = idle.read_line(3s);
    ASSERT_TRUE(line.has_value());
    EXPECT_EQ(line->rfind("error idle timeout", 0), 0u) << *line;
    EXPECT_TRUE(idle.closed_by_peer(2s));
    EXPECT_TRUE(wait_for_connections(0));
}

TEST_F(ExogServerTest, ConnectionSendingLinesIsNotIdle) {
    ExogServerConfig config;
    config.idle_timeout = 400ms;
    start(config);
    TestClient talker(server_->port());
    for (int i = 0; i < 8; ++i) {  // 1.6 s in all, a line every 200 ms
        ASSERT_TRUE(talker.send("x\n"));
        ASSERT_EQ(talker.read_line(), "ok x");
        std::this_thread::sleep_for(200ms);
    }
    // A partial line is not a line: silence after it still counts.
    ASSERT_TRUE(talker.send("half"));
    const auto line = talker.read_line(3s);
    ASSERT_TRUE(line.has_value());
    EXPECT_EQ(line->rfind("error idle timeout", 0), 0u) << *line;
}

TEST_F(ExogServerTest, IdleClientsDoNotKeepOthersOut) {
    ExogServerConfig config;
    config.max_connections = 2;
    config.idle_timeout = 500ms;
    start(config);
    TestClient first(server_->port()), second(server_->port());
    EXPECT_TRUE(wait_for_connections(2));
    {
        TestClient third(server_->port());
        EXPECT_EQ(third.read_line(), "error too many connections (at most 2)");
    }
    EXPECT_TRUE(first.closed_by_peer(3s));
    EXPECT_TRUE(second.closed_by_peer(3s));
    EXPECT_TRUE(wait_for_connections(0));
    TestClient later(server_->port());
    ASSERT_TRUE(later.send("in\n"));
    EXPECT_EQ(later.read_line(), "ok in");
}

TEST_F(ExogServerTest, IdleTimeoutZeroIsNever) {
    ExogServerConfig config;
    config.idle_timeout = 0ms;
    start(config);
    TestClient quiet(server_->port());
    EXPECT_FALSE(quiet.read_line(800ms).has_value());
    ASSERT_TRUE(quiet.send("still\n"));
    EXPECT_EQ(quiet.read_line(), "ok still");
}

TEST_F(ExogServerTest, StopClosesOpenConnections) {
    start();
    TestClient client(server_->port());
    ASSERT_TRUE(client.send("x\n"));
    EXPECT_EQ(client.read_line(), "ok x");
    server_->stop();
    EXPECT_TRUE(client.closed_by_peer());
    server_->stop();  // idempotent
}

}  // namespace
}  // namespace indigologd::exog
