// The port's line check: a plain line decided in C++ gets exactly the
// decision of the full check in Prolog (prolog/em/exog_port.pl), and every
// line that is not plain, or whose decision is not an accepted event or
// request, is the full check's.
#include <gtest/gtest.h>

#include <SWI-Prolog.h>

#include <random>
#include <string>
#include <vector>

#include "cycle/exog_line_check.hpp"
#include "prolog/frame.hpp"
#include "prolog/runtime.hpp"

using indigologd::cycle::ExogLineCheck;

namespace {

const std::vector<std::string> kLines = {
    "ping(12)", "ping(12).", "ping(-3)", "ping(0)", "ping(a)", "ping(12,13)", "ping", "e1", "e1.", "e3",
    "halt", "abort", "pause", "resume", "debug", "status", "halt(1)", "door(kitchen,open)",
    "door(kitchen,ajar)", "door(kitchen,f(open))", "seen(f(g(h(1))))", "seen(x_Y9)", "seen(is)",
    "seen(mod)", "seen(dynamic)", "dynamic(a)", "seen(dynamic(a))", "seen(xor(a,b))", "seen(is(a,b))",
    "moved(a,b)", "moved(-(1),b)", "oops(1)", "never_seen_before_name(1)", "seen(never_made_either(2,3))",
    "seen(123456789012345678)", "seen(007)", "seen(- 1)", "ping( 12)", "ping(12) ", "ping(X)", "'ping'(1)",
    "seen('A b')", "seen([a,b])", "seen(\"s\")", "seen(1.5)", "seen(f(g(h(i(j(k))))))", "tick tock", "",
};

class ExogLineCheckTest : public ::testing::Test {
protected:
    ExogLineCheck check_{indigologd::prolog::Runtime::prolog_dir(), 4096, 4};
};

}  // namespace

TEST_F(ExogLineCheckTest, PlainLinesGetTheFullChecksDecision) {
    // Twice: the second round finds the functors the first one made.
    for (int round = 0; round < 2; ++round) {
        for (const std::string& line : kLines) {
            ExogLineCheck full{indigologd::prolog::Runtime::prolog_dir(), 4096, 4};
            const ExogLineCheck::Decision slow = full.decide_in_prolog(line);
            const ExogLineCheck::Decision fast = check_.decide(line);
            EXPECT_EQ(fast.kind, slow.kind) << line << " (round " << round << ")";
            EXPECT_EQ(fast.text, slow.text) << line << " (round " << round << ")";
        }
    }
}

namespace {

// A random term written the plain way: names, integers, nesting.
std::string random_term(std::mt19937& random, int depth) {
    static const char* names[] = {"ping", "seen", "door", "moved", "dynamic", "kitchen", "open", "halt", "x_Y"};
    static const char* integers[] = {"0", "7", "-3", "12", "123456789012345678"};
    const std::string name = names[random() % 9];
    if (depth == 0 || random() % 3 == 0) return random() % 4 == 0 ? integers[random() % 5] : name;
    std::string term = name + "(";
    const int arity = 1 + static_cast<int>(random() % 3);
    for (int i = 0; i < arity; ++i) term += (i ? "," : "") + random_term(random, depth - 1);
    return term + ")";
}

}  // namespace

TEST_F(ExogLineCheckTest, RandomLinesGetTheFullChecksDecision) {
    // Random plain terms, and the same with one piece put in somewhere
    // (layout, quotes, a leading zero, a variable, a bracket): whatever
    // the C++ reader accepts, the decision and the text are the full check's.
    std::mt19937 random(18);
    const std::string pieces[] = {" ", ".", "'", "[]", "X", "0", "(", ")", ",", "-", "%"};
    ExogLineCheck full{indigologd::prolog::Runtime::prolog_dir(), 4096, 4};
    const std::size_t plain_before = check_.plain_decisions();
    for (int i = 0; i < 3000; ++i) {
        std::string line = random_term(random, 5);
        if (random() % 2) line.insert(random() % (line.size() + 1), pieces[random() % 11]);
        const ExogLineCheck::Decision slow = full.decide_in_prolog(line);
        const ExogLineCheck::Decision fast = check_.decide(line);
        ASSERT_EQ(fast.kind, slow.kind) << line;
        ASSERT_EQ(fast.text, slow.text) << line;
    }
    EXPECT_GT(check_.plain_decisions(), plain_before + 40);  // the test did reach the C++ reader
}

TEST_F(ExogLineCheckTest, DecidesPlainEventsAndRequestsWithoutTheReader) {
    EXPECT_EQ(check_.decide("ping(12).").kind, "action");
    EXPECT_EQ(check_.decide("ping(12).").text, "ping(12)");
    EXPECT_EQ(check_.decide("door(kitchen,open)").kind, "action");
    EXPECT_EQ(check_.decide("halt").kind, "system");
    EXPECT_EQ(check_.plain_decisions(), 4u);
    EXPECT_EQ(check_.decide("ping(a)").kind, "error");
    EXPECT_EQ(check_.decide("oops(1)").kind, "error");  // the domain's own exception
    EXPECT_EQ(check_.decide("ping( 12)").kind, "action");
    EXPECT_EQ(check_.plain_decisions(), 4u);
}

TEST_F(ExogLineCheckTest, AnOperatorFunctorKeepsItsCanonicalText) {
    // writeq/1 writes dynamic(a) as `dynamic a`: the full check's text.
    const ExogLineCheck::Decision decision = check_.decide("dynamic(a)");
    EXPECT_EQ(decision.kind, "action");
    EXPECT_EQ(decision.text, "dynamic a");
}

namespace {
long functors_spent() {
    indigologd::prolog::Frame frame;
    term_t args = PL_new_term_refs(3);
    PL_put_atom_chars(args, "exog_port_new_functors");
    PL_put_variable(args + 1);
    PL_put_variable(args + 2);
    predicate_t flag = PL_predicate("flag", 3, "system");
    long spent = -1;
    if (!PL_unify(args + 1, args + 2) || !PL_call_predicate(nullptr, PL_Q_NORMAL, flag, args) ||
        !PL_get_long(args + 1, &spent))
        return -1;
    return spent;
}
}  // namespace

TEST_F(ExogLineCheckTest, AFunctorNeverMadeIsLeftToTheBudget) {
    // A plain line whose functor does not exist yet is read by the full
    // check, which spends the run's budget of new functors on it; once
    // made, the same functor costs nothing again.
    const long before = functors_spent();
    EXPECT_EQ(check_.decide("seen(brand_new_functor_for_the_test(1))").kind, "action");
    EXPECT_EQ(functors_spent(), before + 1);
    EXPECT_EQ(check_.decide("seen(brand_new_functor_for_the_test(2))").kind, "action");
    EXPECT_EQ(functors_spent(), before + 1);
}
