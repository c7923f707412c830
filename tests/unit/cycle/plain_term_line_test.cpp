// The plain lines the port reads without the Prolog reader: what is plain,
// how it is read, and what is left to the full check.
#include <gtest/gtest.h>

#include "cycle/plain_term_line.hpp"

using indigologd::cycle::PlainTermLine;
using Kind = PlainTermLine::Node::Kind;

namespace {

bool plain(const char* line, std::size_t max_depth = 256) {
    return PlainTermLine::read(line, max_depth).has_value();
}

}  // namespace

TEST(PlainTermLineTest, ReadsNamesIntegersAndCompoundsInPreorder) {
    auto read = PlainTermLine::read("door(kitchen,f(-12,0),x_Y9)", 256);
    ASSERT_TRUE(read);
    const auto& n = read->nodes();
    ASSERT_EQ(n.size(), 6u);
    EXPECT_EQ(n[0].kind, Kind::compound);
    EXPECT_EQ(n[0].name, "door");
    EXPECT_EQ(n[0].arity, 3u);
    EXPECT_EQ(n[1].kind, Kind::atom);
    EXPECT_EQ(n[1].name, "kitchen");
    EXPECT_EQ(n[2].kind, Kind::compound);
    EXPECT_EQ(n[2].arity, 2u);
    EXPECT_EQ(n[3].kind, Kind::integer);
    EXPECT_EQ(n[3].integer, -12);
    EXPECT_EQ(n[4].integer, 0);
    EXPECT_EQ(n[5].name, "x_Y9");
    EXPECT_EQ(read->text(), "door(kitchen,f(-12,0),x_Y9)");
}

TEST(PlainTermLineTest, AFinalFullStopIsNotPartOfTheText) {
    auto read = PlainTermLine::read("ping(3).", 256);
    ASSERT_TRUE(read);
    EXPECT_EQ(read->text(), "ping(3)");
    EXPECT_TRUE(plain("tick"));
    EXPECT_FALSE(plain("tick.."));
    EXPECT_FALSE(plain("."));
    EXPECT_FALSE(plain(""));
}

TEST(PlainTermLineTest, LeavesEverythingElseToTheReader) {
    for (const char* line : {"ping( 3)", "ping(3) ", " ping(3)", "ping(3)%c", "Ping(3)", "_x", "X",
                             "'ping'(3)", "ping(\"s\")", "ping([1])", "ping(1.5)", "ping(1e3)", "ping(0x1F)",
                             "ping(0'a)", "ping(007)", "ping(-0)", "ping(- 1)", "ping(3", "ping(3))", "ping()",
                             "ping(,)", "ping(a,)", "a+b", "-(1)", "ping(12ab)", "ping(1234567890123456789)",
                             "caf\xc3\xa9", "a.b", "ping(X)", "f(g)(h)", "ping(3).\n"}) {
        EXPECT_FALSE(plain(line)) << line;
    }
    EXPECT_TRUE(plain("ping(123456789012345678)"));
}

TEST(PlainTermLineTest, DepthIsBoundedAsTheReaderBoundsIt) {
    EXPECT_TRUE(plain("f(g(h))", 2));
    EXPECT_FALSE(plain("f(g(h(i)))", 2));
    EXPECT_TRUE(plain("f(a,b,c)", 1));
    EXPECT_TRUE(plain("a", 0));
    EXPECT_FALSE(plain("f(a)", 0));
}
