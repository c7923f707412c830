#include "exog/exog_line_text.hpp"

#include <gtest/gtest.h>

namespace indigologd::exog {
namespace {

TEST(ExogLineText, PlainTermPassesThrough) {
    const auto text = exog_line_text("on(3).");
    EXPECT_TRUE(text.ok);
    EXPECT_EQ(text.text, "on(3).");
}

TEST(ExogLineText, JsonIsUnwrapped) {
    const auto text = exog_line_text(R"J(  {"exog": "on(3)"})J");
    EXPECT_TRUE(text.ok);
    EXPECT_EQ(text.text, "on(3)");
}

TEST(ExogLineText, JsonWithoutExogIsRefused) {
    for (const char* line : {R"J({"event":"on(3)"})J", R"J({"exog":3})J", R"J({})J"}) {
        const auto text = exog_line_text(line);
        EXPECT_FALSE(text.ok) << line;
        EXPECT_EQ(text.error, R"J(JSON line must be {"exog":"TERM"})J");
    }
}

TEST(ExogLineText, CurlyTermIsNotJson) {
    const auto text = exog_line_text("{a, b}");
    EXPECT_TRUE(text.ok);
    EXPECT_EQ(text.text, "{a, b}");
}

TEST(ExogLineText, InvalidUtf8IsRefused) {
    for (const std::string& line : {std::string("on(\xff)"), std::string("\xc3"),
                                   std::string("\xe2\x82"), std::string("\xc0\xaf"),
                                   std::string("\xed\xa0\x80")}) {
        const auto text = exog_line_text(line);
        EXPECT_FALSE(text.ok) << line_excerpt(line);
        EXPECT_EQ(text.error, "line is not valid UTF-8");
    }
}

TEST(ExogLineText, Utf8IsAccepted) {
    EXPECT_TRUE(is_valid_utf8("msg('caf\xc3\xa9 \xe2\x82\xac \xf0\x9f\x98\x80')"));
    EXPECT_TRUE(is_valid_utf8(std::string("nul\0inside", 10)));
}

TEST(ExogLineText, ExcerptIsPrintableAndShort) {
    const std::string line = std::string("\x01\xff", 2) + std::string(200, 'a');
    const auto excerpt = line_excerpt(line, 20);
    EXPECT_EQ(excerpt.substr(0, 8), "\\x01\\xff");
    EXPECT_NE(excerpt.find("(202 bytes)"), std::string::npos);
    EXPECT_LT(excerpt.size(), 50u);
}

}  // namespace
}  // namespace indigologd::exog
