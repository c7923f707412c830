// The JSON framing's own reader and writer for flat device messages
// (framing.cpp: flat_json, encode_json_flat) against nlohmann-json: the
// same bytes out, the same messages in, and everything else still
// decided by nlohmann-json.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <random>
#include <string>
#include <vector>

#include "wire/framing.hpp"

using namespace indigologd::wire;

namespace {

// What the writer produced before it had a hand-written path.
std::string dom_encoding(const Message& m) {
    nlohmann::json j;
    switch (m.type) {
        case MessageType::execute:
            j = {{"type", "execute"}, {"n", m.number},
                 {"action_type", m.sensing_action ? "sensing" : "nonsensing"}, {"code", m.text}};
            break;
        case MessageType::sensing: j = {{"type", "sensing"}, {"n", m.number}, {"outcome", m.text}}; break;
        case MessageType::exog: j = {{"type", "exog"}, {"code", m.text}}; break;
        case MessageType::terminate: j = {{"type", "terminate"}}; break;
        case MessageType::hello: j = {{"type", "hello"}, {"device", m.device}}; break;
    }
    return j.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace) + "\n";
}

Decoded decode(const std::string& line) { return decode_frame(Framing::json_lines, line, FrameLimits{}); }

std::vector<std::string> texts() {
    std::vector<std::string> out = {"up", "say('it''s \"done\"')", "a\\b", std::string("tab\there\nnl\r\b\f", 15),
                                    std::string("ctl\x01\x1f\x7f", 6), "caf\xc3\xa9", "bad\xff", "", "0'a"};
    std::mt19937 random(18);
    for (int i = 0; i < 300; ++i) {
        std::string t;
        const int n = static_cast<int>(random() % 12);
        for (int k = 0; k < n; ++k) t += static_cast<char>(random() % 128);
        out.push_back(t);
    }
    return out;
}

}  // namespace

TEST(JsonFraming, EncodingIsByteForByteNlohmanns) {
    for (const std::string& text : texts()) {
        for (MessageType type : {MessageType::execute, MessageType::sensing, MessageType::exog, MessageType::terminate}) {
            Message m;
            m.type = type;
            m.number = 123456789;
            m.sensing_action = text.size() % 2 == 0;
            m.text = text;
            EXPECT_EQ(encode_message(Framing::json_lines, m), dom_encoding(m)) << message_type_name(type) << " " << text;
        }
    }
}

TEST(JsonFraming, FlatMessagesDecodeAsThroughTheDom) {
    // Each line once as written, once with layout and keys in another order.
    const std::vector<std::pair<std::string, std::string>> lines = {
        {R"j({"type":"sensing","n":4,"outcome":"on(3)"})j", R"j( { "outcome" : "on(3)" , "n" : 4 , "type" : "sensing" } )j"},
        {R"j({"type":"sensing","n":-0,"outcome":7})j", R"j({"outcome":7,"n":0,"type":"sensing"})j"},
        {R"j({"type":"exog","code":"say(\"x\/y\\\\z\")"})j", R"j({"code":"say(\"x/y\\\\z\")","type":"exog"})j"},
        {R"j({"type":"execute","n":9,"action_type":"sensing","code":"look"})j",
         R"j({"code":"look","action_type":"sensing","n":9,"type":"execute"})j"},
    };
    for (const auto& [a, b] : lines) {
        const Decoded da = decode(a), db = decode(b);
        ASSERT_TRUE(da.ok) << a << ": " << da.error;
        ASSERT_TRUE(db.ok) << b << ": " << db.error;
        EXPECT_EQ(da.message.type, db.message.type);
        EXPECT_EQ(da.message.number, db.message.number);
        EXPECT_EQ(da.message.text, db.message.text);
        EXPECT_EQ(da.message.sensing_action, db.message.sensing_action);
    }
    EXPECT_EQ(decode(lines[2].first).message.text, "say(\"x/y\\\\z\")");
    EXPECT_EQ(decode(lines[1].first).message.text, "7");
}

TEST(JsonFraming, TheLastOfDuplicateKeysWinsAsInNlohmann) {
    const Decoded d = decode(R"j({"type":"sensing","n":1,"outcome":"a","outcome":"b"})j");
    ASSERT_TRUE(d.ok) << d.error;
    EXPECT_EQ(d.message.text, "b");
}

TEST(JsonFraming, WhatTheFlatReaderDoesNotTakeIsStillDecided) {
    // \u escapes, UTF-8, floats, big numbers, nested values: nlohmann-json's.
    Decoded d = decode(R"j({"type":"exog","code":"caf\u00e9"})j");
    ASSERT_TRUE(d.ok) << d.error;
    EXPECT_EQ(d.message.text, "caf\xc3\xa9");
    d = decode("{\"type\":\"exog\",\"code\":\"'caf\xc3\xa9'\"}");
    ASSERT_TRUE(d.ok) << d.error;
    d = decode(R"j({"type":"sensing","n":2,"outcome":2.5})j");
    ASSERT_TRUE(d.ok) << d.error;
    EXPECT_EQ(d.message.text, "2.5");
    d = decode(R"j({"type":"sensing","n":2,"outcome":"x","extra":{"a":[1,2]}})j");
    ASSERT_TRUE(d.ok) << d.error;
    EXPECT_EQ(d.message.text, "x");
    EXPECT_FALSE(decode(R"j({"type":"sensing","n":2.0,"outcome":"x"})j").ok);
    EXPECT_FALSE(decode(R"j({"type":"sensing","n":"2","outcome":"x"})j").ok);
    EXPECT_FALSE(decode(R"j({"type":"sensing","n":01,"outcome":"x"})j").ok);  // not JSON
    EXPECT_FALSE(decode(R"j({"type":"sensing","n":1,"outcome":"x"} junk)j").ok);
    EXPECT_FALSE(decode("{\"type\":\"exog\",\"code\":\"bad\xff\"}").ok);  // not UTF-8
    EXPECT_FALSE(decode(R"j({"type":"exog","code":"Open"})j").ok);           // a variable
    EXPECT_FALSE(decode(R"j(["type","exog"])j").ok);
    EXPECT_FALSE(decode(R"j({"type":"exog","code":"a")j").ok);
}

TEST(JsonFraming, EncodedMessagesComeBackTheSame) {
    for (const std::string& text : {std::string("say('a\"b\\\\c')"), std::string("f(\"s\\n\")"), std::string("ok")}) {
        Message m;
        m.type = MessageType::sensing;
        m.number = 77;
        m.text = text;
        const std::string line = encode_message(Framing::json_lines, m);
        const Decoded d = decode(line);
        ASSERT_TRUE(d.ok) << line << ": " << d.error;
        EXPECT_EQ(d.message.text, text);
        EXPECT_EQ(d.message.number, 77);
    }
}
