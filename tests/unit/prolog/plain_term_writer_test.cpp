// The plain writer gives writeq/1's text, and writes by itself exactly the
// terms it calls plain: compared with Prolog's writer on chosen terms and
// on random ones built from names, operators, quoted atoms, integers,
// floats, strings and lists.
#include <gtest/gtest.h>

#include <SWI-Prolog.h>

#include <functional>
#include <random>
#include <string>
#include <vector>

#include "../support/prolog_environment.hpp"
#include "prolog/frame.hpp"
#include "prolog/predicate.hpp"
#include "prolog/plain_term_writer.hpp"
#include "prolog/terms.hpp"

using namespace indigologd;

namespace {

::testing::Environment* const prolog_env =
    ::testing::AddGlobalTestEnvironment(new indigologd::testing::PrologEnvironment({}));

struct Written {
    bool plain;
    std::string text;       // the writer's text()
    std::string reference;  // Prolog's writeq text
};

Written write_text(prolog::PlainTermWriter& writer, const std::string& source) {
    prolog::Frame frame;
    term_t term = PL_new_term_ref();
    prolog::parse_term(source, term);
    std::string direct;
    const bool plain = writer.write(term, direct);
    const std::string text = writer.text(term);
    const std::string reference = prolog::text_of(term);
    if (plain) {
        EXPECT_EQ(direct, reference) << source;
    }
    return {plain, text, reference};
}

void call_goal(const char* goal) {
    prolog::Frame frame;
    static const prolog::Predicate call("user", "call", 1);
    term_t term = PL_new_term_ref();
    prolog::parse_term(goal, term);
    ASSERT_TRUE(call.call(term)) << goal;
}

}  // namespace

TEST(PlainTermWriter, WritesPlainTermsItself) {
    prolog::PlainTermWriter writer;
    for (const char* source : {"tick", "inc(3)", "pong(12)", "goto(kitchen,2)", "f(g(h(a_B1)),-7,0)",
                               "clean(room(r1),9223372036854775807)", "f(-9223372036854775807)"}) {
        const Written w = write_text(writer, source);
        EXPECT_TRUE(w.plain) << source;
        EXPECT_EQ(w.text, w.reference) << source;
    }
}

TEST(PlainTermWriter, LeavesTheRestToProlog) {
    prolog::PlainTermWriter writer;
    // Operators (as functors and as names), quoted or non-ASCII names,
    // lists, strings, floats, variables, big integers, `[]`.
    for (const char* source :
         {"a mod b", "mod(a)", "f(mod)", "dynamic(x)", "- 1", "-(1)", "f(a:b)", "'Hello'", "f('a b')", "f('[]')",
          "f([])", "[]", "[a,b]", "f(\"s\")", "f(1.5)", "f(_)", "f(123456789012345678901234567890)", "f('\\xE9\\')",
          "f({a})", "f(a;b)", "'hello'(x)"}) {
        const Written w = write_text(writer, source);
        EXPECT_EQ(w.text, w.reference) << source;
    }
    EXPECT_FALSE(write_text(writer, "a mod b").plain);
    EXPECT_FALSE(write_text(writer, "f(mod)").plain);
    EXPECT_FALSE(write_text(writer, "f('a b')").plain);
    EXPECT_FALSE(write_text(writer, "[a]").plain);
    EXPECT_FALSE(write_text(writer, "f(1.5)").plain);
}

TEST(PlainTermWriter, SeesTheApplicationsOperators) {
    call_goal("op(700, xfx, likes)");
    prolog::PlainTermWriter writer;
    const Written w = write_text(writer, "likes(ann,bob)");
    EXPECT_FALSE(w.plain);
    EXPECT_EQ(w.text, "ann likes bob");
    call_goal("op(0, xfx, likes)");
}

TEST(PlainTermWriter, DeepTermsGoToProlog) {
    prolog::PlainTermWriter writer;
    std::string deep = "a";
    for (int i = 0; i < 100; ++i) deep = "f(" + deep + ")";
    const Written w = write_text(writer, deep);
    EXPECT_FALSE(w.plain);
    EXPECT_EQ(w.text, w.reference);
}

TEST(PlainTermWriter, RandomTermsAgreeWithWriteq) {
    std::mt19937 random(18);
    const std::vector<std::string> names = {"a", "inc", "goto", "x_1", "aB", "mod", "is", "dynamic", "'A'",
                                            "'a b'", "[]", "'[]'", "-", "+", "'\\xE9\\'", "f", "g"};
    const std::vector<std::string> leaves = {"0", "7", "-3", "42", "1.5", "\"s\"", "[a]", "_", "kitchen",
                                             "'Q'", "99999999999999999999"};
    std::function<std::string(int)> term = [&](int depth) -> std::string {
        const int pick = static_cast<int>(random() % 10);
        if (depth > 3 || pick < 3) return random() % 2 ? leaves[random() % leaves.size()] : names[random() % names.size()];
        std::string name = names[random() % names.size()];
        if (name == "[]" || name == "-" || name == "+") name = "f";  // keep the source readable as a call
        const int arity = 1 + static_cast<int>(random() % 3);
        std::string out = name + "(";
        for (int i = 0; i < arity; ++i) out += (i ? "," : "") + term(depth + 1);
        return out + ")";
    };
    prolog::PlainTermWriter writer;
    int plain = 0;
    for (int i = 0; i < 3000; ++i) {
        const std::string source = term(0);
        const Written w = write_text(writer, source);
        EXPECT_EQ(w.text, w.reference) << source;
        plain += w.plain;
    }
    EXPECT_GT(plain, 300);  // the fast path was taken for many of them
}
