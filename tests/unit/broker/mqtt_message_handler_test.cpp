// A broker message's payload is checked as a port line is: read as data,
// one term, an exogenous action of the domain; refused ones never reach
// the sink (and are never called); requests to the daemon are refused.
#include "cycle/mqtt_message_handler.hpp"
#include "prolog/runtime.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <atomic>
#include <fstream>
#include <mutex>
#include <thread>
#include <vector>

namespace indigologd::cycle {
namespace {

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
    std::atomic<bool> ended{false};
    std::vector<em::ExogEvent> events() const {
        std::lock_guard<std::mutex> lock(mutex_);
        return events_;
    }

private:
    mutable std::mutex mutex_;
    std::vector<em::ExogEvent> events_;
};

class PrologDomain : public ::testing::Environment {
public:
    void SetUp() override {
        prolog::Runtime::initialize("unit_broker");
        const std::string path = std::string(TEST_BINARY_DIR) + "/mqtt_handler_domain_" + std::to_string(::getpid()) + ".pl";  // one per test process: ctest runs them side by side
        std::ofstream(path) << "exog_action(answer(N, _)) :- integer(N).\n"
                               "exog_action(thanks).\n"
                               "fly(me) :- halt(7).\n";  // would end the test if ever called
        prolog::Runtime::load_user_files({path});
        std::remove(path.c_str());
    }
};
const auto* const g_domain = ::testing::AddGlobalTestEnvironment(new PrologDomain);

// As on the broker's thread: one thread, its own engine, for every message.
std::vector<std::string> handle_all(MqttMessageHandler& handler, const std::vector<std::string>& payloads) {
    std::vector<std::string> replies;
    std::thread([&] {
        for (const std::string& payload : payloads)
            replies.push_back(handler.handle("team/answers", payload, std::chrono::steady_clock::now()));
    }).join();
    return replies;
}

TEST(MqttMessageHandler, ExogenousActionsAreQueuedWithTheirTopic) {
    RecordingSink sink;
    MqttMessageHandler handler(sink, prolog::Runtime::prolog_dir());
    const auto replies = handle_all(handler, {"answer(1, 1)", "thanks.", " answer(2,4) "});
    for (const auto& reply : replies) EXPECT_EQ(reply, "");
    const auto events = sink.events();
    ASSERT_EQ(events.size(), 3u);
    EXPECT_EQ(events[0].text, "answer(1,1)");
    EXPECT_EQ(events[1].text, "thanks");
    EXPECT_EQ(events[2].text, "answer(2,4)");
    EXPECT_EQ(events[0].source, "mqtt:team/answers");
    EXPECT_EQ(events[0].kind, em::ExogEvent::Kind::action);
}

TEST(MqttMessageHandler, MalformedUnknownAndRequestPayloadsAreRefused) {
    RecordingSink sink;
    MqttMessageHandler handler(sink, prolog::Runtime::prolog_dir());
    const auto replies = handle_all(handler, {"fly(me)", "answer(1", "", "answer(X, 2)", "halt", "a. b.",
                                              "{\"state\":\"running\"}", std::string("answer(\0, 1)", 12)});
    ASSERT_EQ(replies.size(), 8u);
    EXPECT_NE(replies[0].find("not an exogenous action"), std::string::npos) << replies[0];
    for (const auto& reply : replies) EXPECT_NE(reply, "");
    EXPECT_NE(replies[4].find("exogenous port only"), std::string::npos) << replies[4];
    EXPECT_TRUE(sink.events().empty());
}

TEST(MqttMessageHandler, OversizeAndDeepPayloadsAreRefused) {
    RecordingSink sink;
    MqttMessageHandler::Limits limits;
    limits.max_term_chars = 100;
    limits.max_term_depth = 10;
    MqttMessageHandler handler(sink, prolog::Runtime::prolog_dir(), limits);
    const auto replies =
        handle_all(handler, {"answer(1, " + std::string(200, 'a') + ")", "answer(1, " + std::string(20, '[') +
                                                                           std::string(20, ']') + ")"});
    EXPECT_NE(replies[0].find("too long"), std::string::npos) << replies[0];
    EXPECT_NE(replies[1].find("too deep"), std::string::npos) << replies[1];
    EXPECT_TRUE(sink.events().empty());
}

TEST(MqttMessageHandler, AFloodBeyondTheRateIsRefused) {
    RecordingSink sink;
    MqttMessageHandler::Limits limits;
    limits.messages_per_second = 0.001;  // no token comes back during the test
    limits.burst = 2;
    MqttMessageHandler handler(sink, prolog::Runtime::prolog_dir(), limits);
    const auto replies = handle_all(handler, {"thanks", "thanks", "thanks"});
    EXPECT_EQ(replies[0], "");
    EXPECT_EQ(replies[1], "");
    EXPECT_NE(replies[2].find("messages a second"), std::string::npos) << replies[2];
    EXPECT_EQ(sink.events().size(), 2u);
}

TEST(MqttMessageHandler, NothingIsTakenOnceTheRunHasEnded) {
    RecordingSink sink;
    sink.ended = true;
    MqttMessageHandler handler(sink, prolog::Runtime::prolog_dir());
    const auto replies = handle_all(handler, {"thanks"});
    EXPECT_EQ(replies[0], "the run has ended");
    EXPECT_TRUE(sink.events().empty());
}

}  // namespace
}  // namespace indigologd::cycle
