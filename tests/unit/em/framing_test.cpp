// The wire framings of docs/devices.md, decoded from captured lines, split
// across reads, mixed with garbage; and encoded back.
#include <gtest/gtest.h>

#include <chrono>
#include <string>
#include <vector>

#include "wire/frame_decoder.hpp"
#include "wire/framing.hpp"
#include "wire/term_text.hpp"

using namespace indigologd::wire;

namespace {

std::vector<FrameEvent> drain(FrameDecoder& d) {
    std::vector<FrameEvent> out;
    while (auto e = d.next()) out.push_back(*e);
    return out;
}

std::vector<FrameEvent> decode_all(std::string_view bytes, FrameLimits limits = {}) {
    FrameDecoder d(limits);
    d.feed(bytes);
    return drain(d);
}

}  // namespace

TEST(Framing, LegacyCapturedLines) {
    const auto events = decode_all(
        "[unknown,[execute,1,sensing,look(1)]].\n[unknown,[sensing,1,off]].\n"
        "[unknown,[exog_action,on(7)]].\n[unknown,[terminate]].\n");
    ASSERT_EQ(events.size(), 4u);
    for (const auto& e : events) ASSERT_EQ(e.kind, FrameEvent::Kind::message) << e.error;
    EXPECT_EQ(events[0].message.type, MessageType::execute);
    EXPECT_EQ(events[0].message.number, 1);
    EXPECT_TRUE(events[0].message.sensing_action);
    EXPECT_EQ(events[0].message.text, "look(1)");
    EXPECT_EQ(events[1].message.type, MessageType::sensing);
    EXPECT_EQ(events[1].message.text, "off");
    EXPECT_EQ(events[1].message.device, "unknown");
    EXPECT_EQ(events[2].message.type, MessageType::exog);
    EXPECT_EQ(events[2].message.text, "on(7)");
    EXPECT_EQ(events[3].message.type, MessageType::terminate);
}

TEST(Framing, ModernCapturedTerms) {
    FrameDecoder d;
    d.feed("execute(1, up). sensing(up, 1, ok). exog_action(on(3)). terminate. ");
    const auto events = drain(d);
    EXPECT_EQ(d.framing(), Framing::modern_term);
    ASSERT_EQ(events.size(), 4u);
    EXPECT_EQ(events[0].message.type, MessageType::execute);
    EXPECT_EQ(events[0].message.text, "up");
    EXPECT_EQ(events[1].message.type, MessageType::sensing);
    EXPECT_EQ(events[1].message.number, 1);
    EXPECT_EQ(events[1].message.action, "up");
    EXPECT_EQ(events[1].message.text, "ok");
    EXPECT_EQ(events[2].message.text, "on(3)");
    EXPECT_EQ(events[3].message.type, MessageType::terminate);
}

TEST(Framing, JsonLines) {
    FrameDecoder d;
    d.feed("{\"type\":\"hello\",\"device\":\"elevator\"}\n"
           "{\"type\":\"sensing\",\"n\":4,\"outcome\":\"1\"}\n"
           "{\"type\":\"sensing\",\"n\":5,\"outcome\":7}\n"
           "{\"type\":\"exog\",\"code\":\"on(3)\"}\n");
    const auto events = drain(d);
    EXPECT_EQ(d.framing(), Framing::json_lines);
    ASSERT_EQ(events.size(), 4u);
    EXPECT_EQ(events[0].message.type, MessageType::hello);
    EXPECT_EQ(events[0].message.device, "elevator");
    EXPECT_EQ(events[1].message.number, 4);
    EXPECT_EQ(events[1].message.text, "1");
    EXPECT_EQ(events[2].message.text, "7");
    EXPECT_EQ(events[3].message.text, "on(3)");
}

TEST(Framing, EncodeDecodeRoundTripInEveryFraming) {
    const std::vector<Message> messages = [] {
        Message ex;
        ex.type = MessageType::execute;
        ex.number = 12;
        ex.sensing_action = true;
        ex.text = "say('it''s done. ok', [1,2|x], 0'a, \"str\", 0xFF, 'Up')";
        Message se;
        se.type = MessageType::sensing;
        se.number = 12;
        se.action = "look(1)";
        se.text = "'Hello World'";
        Message ex2;
        ex2.type = MessageType::exog;
        ex2.text = "on(3)";
        Message te;
        te.type = MessageType::terminate;
        return std::vector<Message>{ex, se, ex2, te};
    }();
    for (Framing f : {Framing::legacy_term, Framing::modern_term, Framing::json_lines}) {
        std::string bytes;
        for (const auto& m : messages) bytes += encode_message(f, m);
        FrameDecoder d;
        d.feed(bytes);
        const auto events = drain(d);
        ASSERT_EQ(events.size(), messages.size()) << framing_name(f) << ": " << bytes;
        EXPECT_EQ(d.framing(), f);
        for (std::size_t i = 0; i < messages.size(); ++i) {
            ASSERT_EQ(events[i].kind, FrameEvent::Kind::message) << framing_name(f) << events[i].error;
            EXPECT_EQ(events[i].message.type, messages[i].type);
            EXPECT_EQ(events[i].message.number, messages[i].number);
            EXPECT_EQ(events[i].message.text, messages[i].text) << framing_name(f);
        }
        if (f != Framing::modern_term) {
            EXPECT_TRUE(events[0].message.sensing_action) << framing_name(f);
        }
    }
}

TEST(Framing, LegacyEncodingMatchesCapturedLine) {
    Message m;
    m.type = MessageType::execute;
    m.number = 1;
    m.sensing_action = true;
    m.text = "look(1)";
    EXPECT_EQ(encode_message(Framing::legacy_term, m), "[unknown,[execute,1,sensing,look(1)]].\n");
    EXPECT_EQ(encode_message(Framing::modern_term, m), "execute(1, look(1)). ");
    m.type = MessageType::terminate;
    EXPECT_EQ(encode_message(Framing::legacy_term, m), "[unknown,[terminate]].\n");
    m.type = MessageType::hello;
    EXPECT_EQ(encode_message(Framing::legacy_term, m), "");
}

TEST(Framing, PartialReadsByteByByte) {
    const std::string bytes =
        "[unknown,[sensing,1,'a. b']].\n[unknown,[exog_action,f(0'., \"x. y\")]].\n[unknown,[sensing,2,3.5]].\n";
    FrameDecoder d;
    std::vector<FrameEvent> events;
    for (char c : bytes) {
        d.feed(std::string_view(&c, 1));
        for (auto e = d.next(); e; e = d.next()) events.push_back(*e);
    }
    ASSERT_EQ(events.size(), 3u);
    EXPECT_EQ(events[0].message.text, "'a. b'");
    EXPECT_EQ(events[1].message.text, "f(0'., \"x. y\")");
    EXPECT_EQ(events[2].message.text, "3.5");
}

TEST(Framing, NoFrameUntilTheTerminatorArrives) {
    FrameDecoder d;
    d.feed("execute(1, up).");
    EXPECT_FALSE(d.next());  // `.` then end of input might be `.5` or `.(`: wait
    d.feed(" ");
    auto e = d.next();
    ASSERT_TRUE(e);
    EXPECT_EQ(e->message.text, "up");
}

TEST(Framing, NestedTermsAndSymbolAtoms) {
    const auto events = decode_all(
        "[unknown,[sensing,1,f([a,[b,(c;d)]],{e},g(h(i(j))))]].\n"
        "[unknown,[exog_action,f=..[f,a]]].\n"
        "[unknown,[exog_action,- (1)]].\n");
    ASSERT_EQ(events.size(), 3u);
    EXPECT_EQ(events[0].kind, FrameEvent::Kind::message) << events[0].error;
    EXPECT_EQ(events[0].message.text, "f([a,[b,(c;d)]],{e},g(h(i(j))))");
    EXPECT_EQ(events[1].kind, FrameEvent::Kind::message) << events[1].error;
    EXPECT_EQ(events[1].message.text, "f=..[f,a]");
    EXPECT_EQ(events[2].kind, FrameEvent::Kind::message) << events[2].error;
}

TEST(Framing, UnquotedAtomWithSpaceCostsOneFrame) {
    const auto events = decode_all(
        "[unknown,[exog_action,on(1)]].\n"
        "[unknown,[exog_action,Hello World]].\n"
        "[unknown,[exog_action,on(2)]].\n");
    ASSERT_EQ(events.size(), 3u);
    EXPECT_EQ(events[0].kind, FrameEvent::Kind::message);
    EXPECT_EQ(events[1].kind, FrameEvent::Kind::bad_frame);
    EXPECT_NE(events[1].error.find("side by side"), std::string::npos) << events[1].error;
    EXPECT_EQ(events[2].kind, FrameEvent::Kind::message);
    EXPECT_EQ(events[2].message.text, "on(2)");
}

TEST(Framing, OperatorsBetweenWordsAreFine) {
    EXPECT_EQ(check_term_syntax("X is Y mod 2", 10), "");
    EXPECT_EQ(check_term_syntax("a:-b,c", 10), "");
    EXPECT_EQ(check_term_syntax("'move 10 cm'", 10), "");
    EXPECT_NE(check_term_syntax("move 10 cm", 10), "");
    EXPECT_NE(check_term_syntax("f(a", 10), "");
    EXPECT_NE(check_term_syntax("f(a))", 10), "");
    EXPECT_NE(check_term_syntax("f(a,,b)", 10), "");
    EXPECT_NE(check_term_syntax("'unclosed", 10), "");
    EXPECT_NE(check_term_syntax("", 10), "");
    EXPECT_NE(check_term_syntax("f(\x01)", 10), "");
}

TEST(Framing, GarbageBetweenHealthyFramesIsReportedAndSkipped) {
    const auto events = decode_all(
        "[unknown,[sensing,1,ok]].\n"
        "[unknown,[bogus,1]].\n"
        "[unknown,[sensing,x,ok]].\n"
        "[unknown,[sensing,1,f(a]].\n"
        "junk without brackets.\n"
        "[unknown,[sensing,2,ok]].\n");
    ASSERT_EQ(events.size(), 6u);
    EXPECT_EQ(events[0].kind, FrameEvent::Kind::message);
    for (int i = 1; i <= 4; ++i) EXPECT_EQ(events[i].kind, FrameEvent::Kind::bad_frame) << i;
    EXPECT_EQ(events[5].kind, FrameEvent::Kind::message);
    EXPECT_EQ(events[5].message.number, 2);
}

TEST(Framing, BadJsonLinesAreSkipped) {
    const auto events = decode_all(
        "{\"type\":\"hello\",\"device\":\"d\"}\n"
        "{not json\n"
        "[1,2]\n"
        "{\"type\":\"sensing\",\"n\":\"1\",\"outcome\":\"x\"}\n"
        "{\"type\":\"exog\",\"code\":\"Hello World\"}\n"
        "{\"type\":\"exog\",\"code\":\"on(1)\"}\n");
    ASSERT_EQ(events.size(), 6u);
    for (int i = 1; i <= 4; ++i) EXPECT_EQ(events[i].kind, FrameEvent::Kind::bad_frame) << i;
    EXPECT_EQ(events[5].kind, FrameEvent::Kind::message);
}

TEST(Framing, OversizeFrameFailsTheStream) {
    FrameLimits limits;
    limits.max_frame_bytes = 1024;
    FrameDecoder d(limits);
    d.feed("[unknown,[sensing,1,ok]].\n[unknown,[exog_action,'");
    d.feed(std::string(2000, 'a'));
    auto first = d.next();
    ASSERT_TRUE(first);
    EXPECT_EQ(first->kind, FrameEvent::Kind::message);  // what came before is kept
    EXPECT_FALSE(d.next());
    EXPECT_TRUE(d.failed());
    EXPECT_NE(d.failure().find("longer"), std::string::npos);
}

TEST(Framing, OversizeJsonLineFailsTheStream) {
    FrameLimits limits;
    limits.max_frame_bytes = 100;
    FrameDecoder d(limits);
    d.feed("{\"type\":\"exog\",\"code\":\"" + std::string(200, 'a') + "\"}\n");
    EXPECT_FALSE(d.next());
    EXPECT_TRUE(d.failed());
}

TEST(Framing, DeepNestingFailsTheStream) {
    FrameLimits limits;
    limits.max_depth = 50;
    FrameDecoder d(limits);
    d.feed("[unknown,[exog_action," + std::string(100, '[') + std::string(100, ']') + "]].\n");
    EXPECT_FALSE(d.next());
    EXPECT_TRUE(d.failed());
}

TEST(Framing, UnknownFirstBytesFailTheStream) {
    FrameDecoder d;
    d.feed("\x16\x03\x01 hello");
    EXPECT_FALSE(d.next());
    EXPECT_TRUE(d.failed());
}

TEST(Framing, GivenFramingSkipsDetection) {
    FrameDecoder d({}, Framing::modern_term);
    d.feed("sensing(a, 3, ok). ");
    auto e = d.next();
    ASSERT_TRUE(e);
    EXPECT_EQ(e->message.number, 3);
}

TEST(Framing, QuotedAtomsAndEscapes) {
    const auto events = decode_all(
        "exog_action('don''t. stop'). exog_action('back\\\\slash. '). "
        "exog_action(\"a \\\" quote. \"). exog_action(0''). ");
    ASSERT_EQ(events.size(), 4u);
    EXPECT_EQ(events[0].message.text, "'don''t. stop'");
    EXPECT_EQ(events[1].message.text, "'back\\\\slash. '");
    EXPECT_EQ(events[2].message.text, "\"a \\\" quote. \"");
    EXPECT_EQ(events[3].kind, FrameEvent::Kind::message) << events[3].error;
}

TEST(TermText, SplitAndFunctor) {
    EXPECT_EQ(split_bracketed("[a, f(b,c), 'x,y']"), (std::vector<std::string>{"a", "f(b,c)", "'x,y'"}));
    EXPECT_TRUE(split_bracketed("[a](b)").empty());
    EXPECT_EQ(leading_functor("execute(1, up)"), "execute");
    EXPECT_EQ(leading_functor("terminate"), "terminate");
    EXPECT_EQ(leading_functor("X"), "");
    EXPECT_EQ(quote_atom("elevator"), "elevator");
    EXPECT_EQ(quote_atom("my dev"), "'my dev'");
    EXPECT_EQ(quote_atom("it's"), "'it\\'s'");
}

TEST(Framing, LongFramesInSmallPiecesCostLinearTime) {
    // 60 KB arriving 3 bytes at a time: a decoder that rescanned the whole
    // pending frame on every read would do about 600 million steps here.
    const std::string big = "[unknown,[exog_action,f('" + std::string(30000, 'a') + "', \"" +
                            std::string(30000, 'b') + "\")]].\n";
    FrameLimits limits;
    FrameDecoder d(limits);
    std::vector<FrameEvent> events;
    const auto start = std::chrono::steady_clock::now();
    for (std::size_t at = 0; at < big.size(); at += 3) {
        d.feed(std::string_view(big).substr(at, 3));
        while (auto e = d.next()) events.push_back(*e);
    }
    const auto ms =
        std::chrono::duration_cast<std::chrono::milliseconds>(std::chrono::steady_clock::now() - start).count();
    ASSERT_EQ(events.size(), 1u);
    EXPECT_EQ(events[0].kind, FrameEvent::Kind::message) << events[0].error;
    EXPECT_LT(ms, 500);
    const std::string json = "{\"type\":\"exog\",\"code\":\"'" + std::string(60000, 'c') + "'\"}\n";
    FrameDecoder j;
    std::size_t frames = 0;
    for (std::size_t at = 0; at < json.size(); at += 3) {
        j.feed(std::string_view(json).substr(at, 3));
        while (j.next()) ++frames;
    }
    EXPECT_EQ(frames, 1u);
}

TEST(Framing, VariablesInCodesAndOutcomesAreRefused) {
    const auto events = decode_all(
        "[unknown,[sensing,1,Open]].\n"
        "[unknown,[exog_action,on(_)]].\n"
        "[unknown,[exog_action,on('X', \"Y\", 0'Z, 0xAB)]].\n");
    ASSERT_EQ(events.size(), 3u);
    EXPECT_EQ(events[0].kind, FrameEvent::Kind::bad_frame);
    EXPECT_NE(events[0].error.find("variable"), std::string::npos) << events[0].error;
    EXPECT_EQ(events[1].kind, FrameEvent::Kind::bad_frame);
    EXPECT_EQ(events[2].kind, FrameEvent::Kind::message) << events[2].error;
    FrameDecoder json;
    json.feed("{\"type\":\"exog\",\"code\":\"on(N)\"}\n");
    auto e = json.next();
    ASSERT_TRUE(e);
    EXPECT_EQ(e->kind, FrameEvent::Kind::bad_frame);
}
