#include "broker/broker_config.hpp"
#include "broker/broker_client.hpp"
#include "broker/publish_code.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

using namespace indigologd::broker;

TEST(PublishCode, TopicAndPayloadComeApart) {
    std::string why;
    auto code = parse_publish_code("mqtt_publish('team/answers',answer(2,4))", why);
    ASSERT_TRUE(code) << why;
    EXPECT_EQ(code->topic, "team/answers");
    EXPECT_EQ(code->payload, "answer(2,4)");
    code = parse_publish_code("mqtt_publish(calls, f('a, b', [1,2], \"x)\"))", why);
    ASSERT_TRUE(code) << why;
    EXPECT_EQ(code->topic, "calls");
    EXPECT_EQ(code->payload, "f('a, b', [1,2], \"x)\")");
}

TEST(PublishCode, QuotedTopicsAreUnquoted) {
    EXPECT_EQ(unquote_atom("'it''s/a\\\\b'"), "it's/a\\b");
    EXPECT_EQ(unquote_atom("plain"), "plain");
    EXPECT_FALSE(unquote_atom("'bad\\x41\\'"));
    EXPECT_FALSE(unquote_atom("'open"));
}

TEST(PublishCode, BadCodesAreRefusedWithAReason) {
    std::string why;
    EXPECT_FALSE(parse_publish_code("up", why));
    EXPECT_NE(why, "");
    EXPECT_FALSE(parse_publish_code("mqtt_publish('t')", why));
    EXPECT_FALSE(parse_publish_code("mqtt_publish('t/+', a)", why));
    EXPECT_NE(why.find("wildcard"), std::string::npos) << why;
    EXPECT_FALSE(parse_publish_code("mqtt_publish(t, f(_123))", why));
    EXPECT_NE(why.find("ground"), std::string::npos) << why;
}

TEST(BrokerConfig, AddressesParse) {
    BrokerConfig config;
    std::string why;
    ASSERT_TRUE(parse_broker_address("localhost:1884", config, why)) << why;
    EXPECT_EQ(config.host, "localhost");
    EXPECT_EQ(config.port, 1884);
    ASSERT_TRUE(parse_broker_address("broker.lan", config, why));
    EXPECT_EQ(config.port, 1883);
    ASSERT_TRUE(parse_broker_address("[::1]:1999", config, why));
    EXPECT_EQ(config.host, "::1");
    EXPECT_EQ(config.port, 1999);
    EXPECT_FALSE(parse_broker_address("host:", config, why));
    EXPECT_FALSE(parse_broker_address("host:70000", config, why));
    EXPECT_FALSE(parse_broker_address(":1883", config, why));
    EXPECT_FALSE(parse_broker_address("host:12x", config, why));
}

TEST(BrokerConfig, AgentNamesAreOneTopicLevel) {
    EXPECT_EQ(agent_name_problem("asker"), "");
    EXPECT_NE(agent_name_problem(""), "");
    EXPECT_NE(agent_name_problem("a/b"), "");
    EXPECT_NE(agent_name_problem("a+"), "");
    EXPECT_NE(agent_name_problem("#"), "");
    BrokerConfig config;
    config.agent = "asker";
    EXPECT_EQ(config.status_topic(), "indigologd/asker/status");
    EXPECT_EQ(config.trace_topic(), "indigologd/asker/trace");
    EXPECT_EQ(config.client_id(), "indigologd-asker");
}

TEST(StatusPayload, SaysStateHistoryAndLastAction) {
    StatusReport report;
    report.state = "waiting";
    report.history_length = 4;
    report.last_action = "ask(3)";
    auto json = nlohmann::json::parse(status_payload("asker", report));
    EXPECT_EQ(json["agent"], "asker");
    EXPECT_EQ(json["state"], "waiting");
    EXPECT_EQ(json["history_length"], 4);
    EXPECT_EQ(json["last_action"], "ask(3)");
    EXPECT_FALSE(json.contains("status"));
    report.state = "ended";
    report.end_status = "final";
    json = nlohmann::json::parse(status_payload("asker", report));
    EXPECT_EQ(json["status"], "final");
}
