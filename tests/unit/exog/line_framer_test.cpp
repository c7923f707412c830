#include "wire/line_framer.hpp"
#include "exog/line_rate_limiter.hpp"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace indigologd::wire {
namespace {
using exog::LineRateLimiter;

struct Collected {
    std::vector<std::string> lines;
    LineFramer::LineCallback callback() {
        return [this](std::string_view line) {
            lines.emplace_back(line);
            return true;
        };
    }
};

TEST(LineFramer, SplitsLinesAndStripsCarriageReturn) {
    LineFramer framer(100);
    Collected out;
    EXPECT_EQ(framer.feed("on(3).\nheat\r\n\n", out.callback()), LineFramer::Status::ok);
    EXPECT_EQ(out.lines, (std::vector<std::string>{"on(3).", "heat", ""}));
    EXPECT_EQ(framer.pending_bytes(), 0u);
}

TEST(LineFramer, JoinsALineSplitAcrossChunks) {
    LineFramer framer(100);
    Collected out;
    framer.feed("on", out.callback());
    framer.feed("(3", out.callback());
    EXPECT_TRUE(out.lines.empty());
    framer.feed(").\nhe", out.callback());
    EXPECT_EQ(out.lines, (std::vector<std::string>{"on(3)."}));
    EXPECT_EQ(framer.pending_bytes(), 2u);
    EXPECT_EQ(framer.finish(out.callback()), LineFramer::Status::ok);
    EXPECT_EQ(out.lines.back(), "he");
}

TEST(LineFramer, LongLineFailsWithoutBufferingIt) {
    LineFramer framer(1024);
    Collected out;
    const std::string chunk(600, 'x');
    EXPECT_EQ(framer.feed(chunk, out.callback()), LineFramer::Status::ok);
    EXPECT_EQ(framer.feed(chunk, out.callback()), LineFramer::Status::line_too_long);
    EXPECT_EQ(framer.pending_bytes(), 0u);
    // Spent: the rest of a 10 MB line is dropped, never held.
    for (int i = 0; i < 100; ++i) framer.feed(std::string(100000, 'y'), out.callback());
    EXPECT_EQ(framer.feed("ok\n", out.callback()), LineFramer::Status::stopped);
    EXPECT_EQ(framer.pending_bytes(), 0u);
    EXPECT_TRUE(out.lines.empty());
}

TEST(LineFramer, LongCompleteLineInOneChunkFails) {
    LineFramer framer(10);
    Collected out;
    EXPECT_EQ(framer.feed("short\n" + std::string(11, 'x') + "\nlater\n", out.callback()),
              LineFramer::Status::line_too_long);
    EXPECT_EQ(out.lines, (std::vector<std::string>{"short"}));
}

TEST(LineFramer, ExactlyMaxIsAccepted) {
    LineFramer framer(10);
    Collected out;
    EXPECT_EQ(framer.feed(std::string(10, 'x') + "\r\n", out.callback()), LineFramer::Status::ok);
    ASSERT_EQ(out.lines.size(), 1u);
}

TEST(LineFramer, CallbackStops) {
    LineFramer framer(100);
    int seen = 0;
    const auto status = framer.feed("a\nb\nc\n", [&](std::string_view) { return ++seen < 2; });
    EXPECT_EQ(status, LineFramer::Status::stopped);
    EXPECT_EQ(seen, 2);
}

TEST(LineFramer, BinaryBytesPassThrough) {
    LineFramer framer(100);
    Collected out;
    const std::string garbage("\x00\x01\xff\xfe", 4);
    framer.feed(garbage + "\n", out.callback());
    ASSERT_EQ(out.lines.size(), 1u);
    EXPECT_EQ(out.lines[0], garbage);
}

TEST(LineRateLimiter, BurstThenRefillAtTheRate) {
    using namespace std::chrono_literals;
    const auto t0 = LineRateLimiter::Clock::time_point{} + 1h;
    LineRateLimiter limiter(10, 5, t0);
    for (int i = 0; i < 5; ++i) EXPECT_TRUE(limiter.allow(t0)) << i;
    EXPECT_FALSE(limiter.allow(t0));
    EXPECT_TRUE(limiter.allow(t0 + 100ms));  // one token per 100 ms
    EXPECT_FALSE(limiter.allow(t0 + 100ms));
    // Never more than the burst, however long the pause.
    const auto later = t0 + 1h;
    for (int i = 0; i < 5; ++i) EXPECT_TRUE(limiter.allow(later));
    EXPECT_FALSE(limiter.allow(later));
}

TEST(LineRateLimiter, ZeroRateMeansNoLimit) {
    LineRateLimiter limiter(0, 1);
    for (int i = 0; i < 1000; ++i) EXPECT_TRUE(limiter.allow(LineRateLimiter::Clock::now()));
}

}  // namespace
}  // namespace indigologd::wire
