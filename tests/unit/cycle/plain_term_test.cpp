// The term of a plain line, built without the reader, is the term Prolog's
// reader reads from the same text: on chosen lines and on random ones made
// of names (operators among them), integers and compounds, some of which
// are not plain (they are the reader's alone).
#include <gtest/gtest.h>

#include <SWI-Prolog.h>

#include <functional>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "cycle/plain_term.hpp"
#include "cycle/plain_term_line.hpp"
#include "prolog/frame.hpp"
#include "prolog/terms.hpp"

using indigologd::cycle::PlainTermLine;
using indigologd::cycle::put_plain_term;

namespace {

// Whether the line is plain; when it is, the built term must be the read
// one (==/2: same structure, names and integers).
bool agrees(const std::string& line) {
    indigologd::prolog::Frame frame;
    const std::optional<PlainTermLine> plain = PlainTermLine::read(line, 64);
    if (!plain) return false;
    term_t built = PL_new_term_ref();
    term_t read = PL_new_term_ref();
    EXPECT_TRUE(put_plain_term(*plain, built)) << line;
    indigologd::prolog::parse_term(line, read);
    EXPECT_EQ(PL_compare(built, read), 0)
        << line << ": built " << indigologd::prolog::text_of(built) << ", read "
        << indigologd::prolog::text_of(read);
    return true;
}

}  // namespace

TEST(PlainTermTest, BuildsWhatTheReaderReads) {
    for (const char* line : {"tick", "ping(12)", "ping(12).", "ping(-3)", "ping(0)", "door(kitchen,f(-12,0),x_Y9)",
                             "seen(is)", "seen(mod)", "seen(dynamic)", "dynamic(a)", "mod(1,2)", "is(a,b)",
                             "f(g(h(i(j(k)))))", "ping(123456789012345678)", "ping(-123456789012345678)",
                             "a(b,c,d,e,f,g)", "xor(a,b)", "e(ping(3),1)"}) {
        EXPECT_TRUE(agrees(line)) << line;
    }
}

TEST(PlainTermTest, RandomLinesAgreeWithTheReader) {
    std::mt19937 random(21);
    const std::vector<std::string> names = {"a", "inc", "goto", "x_1", "aB", "mod", "is", "dynamic", "xor",
                                            "rem", "f", "g", "spy", "table", "e"};
    const std::vector<std::string> leaves = {"0", "7", "-3", "42", "-0", "007", "1.5", "kitchen", "'Q'", "X",
                                             "123456789012345678", "-99"};
    std::function<std::string(int)> term = [&](int depth) -> std::string {
        if (depth > 4 || random() % 10 < 3)
            return random() % 2 ? leaves[random() % leaves.size()] : names[random() % names.size()];
        const std::string name = names[random() % names.size()];
        const int arity = 1 + static_cast<int>(random() % 4);
        std::string out = name + "(";
        for (int i = 0; i < arity; ++i) out += (i ? "," : "") + term(depth + 1);
        return out + ")";
    };
    int plain = 0;
    for (int i = 0; i < 3000; ++i) {
        const std::string line = term(0);
        if (line.empty() || !(line[0] >= 'a' && line[0] <= 'z')) continue;  // not a call's text
        plain += agrees(line);
    }
    EXPECT_GT(plain, 500);  // many were built, not only read
}
