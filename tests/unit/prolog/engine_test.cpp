// The engine layer: queries, frames, exceptions turned into C++ errors, the
// engine still usable after an error, loading errors with file:line, and the
// step interrupt (including a stale signal after its step ended).
#include <gtest/gtest.h>

#include <SWI-Prolog.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <thread>

#include <unistd.h>

#include "../support/prolog_environment.hpp"
#include "prolog/frame.hpp"
#include "prolog/predicate.hpp"
#include "prolog/prolog_error.hpp"
#include "prolog/runtime.hpp"
#include "prolog/step_interrupt.hpp"
#include "prolog/terms.hpp"
#include "prolog/thread_engine.hpp"

using namespace indigologd;
using indigologd::testing::source_path;

namespace {

::testing::Environment* const prolog_env =
    ::testing::AddGlobalTestEnvironment(new indigologd::testing::PrologEnvironment(
        {source_path("tests/unit/prolog/engine_fixture.pl")}));

bool call_text(const char* goal_text) {
    prolog::Frame frame;
    static const prolog::Predicate call("user", "call", 1);
    term_t goal = PL_new_term_ref();
    prolog::parse_term(goal_text, goal);
    return call.call(goal);
}

}  // namespace

TEST(Predicate, SucceedsAndKeepsBindings) {
    prolog::Frame frame;
    prolog::Predicate length("user", "length", 2);
    term_t args = PL_new_term_refs(2);
    prolog::parse_term("[a,b,c]", args);
    ASSERT_TRUE(length.call(args));
    int n = 0;
    ASSERT_TRUE(PL_get_integer(args + 1, &n));
    EXPECT_EQ(n, 3);
}

TEST(Predicate, FailsWithoutException) {
    EXPECT_FALSE(call_text("member(z, [a,b])"));
    EXPECT_EQ(PL_exception(0), 0u);
}

TEST(Predicate, ExceptionBecomesPrologErrorWithMessage) {
    try {
        call_text("atom_length(_, _)");
        FAIL() << "expected a PrologError";
    } catch (const prolog::PrologError& error) {
        EXPECT_FALSE(error.interrupted());
        EXPECT_NE(std::string(error.what()).find("not sufficiently instantiated"), std::string::npos)
            << error.what();
    }
    EXPECT_EQ(PL_exception(0), 0u) << "the exception must be cleared";
}

TEST(Predicate, EngineReusableAfterErrors) {
    for (int i = 0; i < 100; ++i) {
        EXPECT_THROW(call_text("throw(my_error(i))"), prolog::PrologError);
        EXPECT_TRUE(call_text("fixture_fact(2)"));
    }
}

TEST(Predicate, UserExceptionTermIsInTheMessage) {
    try {
        call_text("throw(my_error(42))");
        FAIL();
    } catch (const prolog::PrologError& error) {
        EXPECT_NE(std::string(error.what()).find("my_error(42)"), std::string::npos) << error.what();
    }
}

TEST(Frame, DiscardUndoesBindings) {
    term_t outer = PL_new_term_ref();
    {
        prolog::Frame frame;
        term_t value = PL_new_term_ref();
        PL_put_atom_chars(value, "bound");
        ASSERT_TRUE(PL_unify(outer, value));
        EXPECT_FALSE(PL_is_variable(outer));
    }
    EXPECT_TRUE(PL_is_variable(outer));
}

TEST(Frame, KeepRetainsBindings) {
    term_t outer = PL_new_term_ref();
    {
        prolog::Frame frame;
        frame.keep();
        term_t value = PL_new_term_ref();
        PL_put_atom_chars(value, "kept");
        ASSERT_TRUE(PL_unify(outer, value));
    }
    EXPECT_EQ(prolog::text_of(outer), "kept");
}

TEST(Terms, ParseAndPrintRoundTrip) {
    prolog::Frame frame;
    term_t t = PL_new_term_ref();
    prolog::parse_term("go('New York', [1, 2.5], \"s\")", t);
    EXPECT_EQ(prolog::text_of(t), "go('New York',[1,2.5],\"s\")");
    int arity = 0;
    EXPECT_EQ(prolog::functor_name(t, &arity), "go");
    EXPECT_EQ(arity, 3);
}

TEST(Terms, SyntaxErrorIsReported) {
    prolog::Frame frame;
    term_t t = PL_new_term_ref();
    EXPECT_THROW(prolog::parse_term("foo(", t), prolog::PrologError);
    EXPECT_EQ(PL_exception(0), 0u);
    prolog::parse_term("ok", t);  // and the engine goes on
    EXPECT_EQ(prolog::text_of(t), "ok");
}

TEST(Loading, SyntaxErrorNamesFileAndLine) {
    try {
        prolog::Runtime::load_user_files({source_path("tests/unit/prolog/syntax_error_fixture.pl")});
        FAIL() << "expected a load error";
    } catch (const prolog::PrologError& error) {
        std::string text = error.what();
        EXPECT_NE(text.find("syntax_error_fixture.pl:4"), std::string::npos) << text;
        EXPECT_NE(text.find("yntax error"), std::string::npos) << text;
    }
    EXPECT_TRUE(call_text("fixture_fact(1)")) << "earlier files stay loaded";
}

TEST(Loading, MissingFileIsAnError) {
    EXPECT_THROW(prolog::Runtime::load_user_files({"/nonexistent/domain.pl"}), prolog::PrologError);
}

TEST(ThreadEngine, OtherThreadsQueryWithTheirOwnEngine) {
    bool found = false;
    std::thread worker([&] {
        prolog::ThreadEngine engine;
        found = call_text("fixture_fact(3)");
    });
    worker.join();
    EXPECT_TRUE(found);
}

// One StepInterrupt per process: the handler is installed once.
prolog::StepInterrupt& step_interrupt() {
    static prolog::StepInterrupt interrupt;
    return interrupt;
}

// Runs `goal` as a step that another thread interrupts after 50 ms; true
// when the goal was left by the step interrupt.
bool interrupted_after_50ms(const char* goal) {
    auto& interrupt = step_interrupt();
    interrupt.begin_step();
    std::thread raiser([&] {
        std::this_thread::sleep_for(std::chrono::milliseconds(50));
        interrupt.raise();
    });
    bool interrupted = false;
    try {
        call_text(goal);
    } catch (const prolog::PrologError& error) {
        interrupted = error.interrupted();
    }
    interrupt.end_step();
    raiser.join();
    return interrupted;
}

TEST(StepInterrupt, AbortsTheRunningStep) {
    EXPECT_TRUE(interrupted_after_50ms("spin_forever"));
    EXPECT_TRUE(call_text("fixture_fact(1)"));
}

TEST(StepInterrupt, InterruptsBlockingSleep) {
    EXPECT_TRUE(interrupted_after_50ms("sleep(30)"));
}

namespace {

// A foreign predicate that handles the pending signals, as some of
// SWI-Prolog's own do, and succeeds although the handler raised: SWI then
// clears the exception with a warning, and the step's interrupt is lost.
foreign_t swallow_one_interrupt() {
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(5);
    while (PL_handle_signals() >= 0 && std::chrono::steady_clock::now() < deadline)
        std::this_thread::sleep_for(std::chrono::microseconds(100));
    return TRUE;
}

}  // namespace

TEST(StepInterrupt, ALostInterruptIsSentAgain) {
    auto& interrupt = step_interrupt();
    PL_register_foreign("swallow_one_interrupt", 0, reinterpret_cast<pl_function_t>(swallow_one_interrupt), 0);
    const auto resent_before = interrupt.resent();
    // The first signal is swallowed; the spin would run its 5 s through
    // unless the signal came again.
    EXPECT_TRUE(interrupted_after_50ms("swallow_one_interrupt, spin_seconds(5)"));
    EXPECT_GE(interrupt.resent(), resent_before + 1);
    EXPECT_TRUE(call_text("fixture_fact(1)"));
}

TEST(StepInterrupt, ADeliveredInterruptIsNotSentAgain) {
    auto& interrupt = step_interrupt();
    const auto resent_before = interrupt.resent();
    EXPECT_TRUE(interrupted_after_50ms("spin_forever"));
    // Past the first re-send's time: the step it was raised for is over.
    interrupt.begin_step();
    EXPECT_NO_THROW(EXPECT_TRUE(call_text("spin_seconds(0.2)")));
    interrupt.end_step();
    EXPECT_EQ(interrupt.resent(), resent_before);
}

TEST(StepInterrupt, NoStepNoSignal) {
    auto& interrupt = step_interrupt();
    EXPECT_FALSE(interrupt.raise());
    EXPECT_TRUE(call_text("fixture_fact(1)"));
}

TEST(StepInterrupt, StaleSignalDoesNotAbortLaterQueries) {
    auto& interrupt = step_interrupt();
    // The signal is raised while step 1 runs, but step 1 ends before the
    // engine runs Prolog again: it is delivered during later queries.
    interrupt.begin_step();
    ASSERT_TRUE(interrupt.raise());
    interrupt.end_step();
    EXPECT_NO_THROW(EXPECT_TRUE(call_text("fixture_fact(1)")));  // bookkeeping, not a step
    interrupt.begin_step();                                    // the next step
    EXPECT_NO_THROW(EXPECT_TRUE(call_text("count_to(100000)")));
    interrupt.end_step();
}

TEST(StepInterrupt, EachStepHasItsOwnGeneration) {
    auto& interrupt = step_interrupt();
    auto before = interrupt.generation();
    interrupt.begin_step();
    interrupt.end_step();
    interrupt.begin_step();
    interrupt.end_step();
    EXPECT_EQ(interrupt.generation(), before + 2);
}

namespace {

// More texts than Prolog's stack of string buffers holds (about 2^20): had
// one outlived its call, Prolog would abort the process with "Too many
// stacked strings", as a run of a million actions once did.
constexpr int kManyTexts = 1100000;

}  // namespace

TEST(Terms, TextsOnTheMainEngineDoNotPileUp) {
    prolog::Frame frame;
    term_t term = PL_new_term_ref();
    prolog::parse_term("f(x, 'A b', [1, 2])", term);
    std::size_t total = 0;
    for (int i = 0; i < kManyTexts; ++i) total += prolog::text_of(term, i % 2 == 0).size();
    EXPECT_EQ(prolog::text_of(term), "f(x,'A b',[1,2])");
    EXPECT_GT(total, 0u);
}

TEST(Terms, TextsOnAnotherThreadDoNotPileUp) {
    // The exogenous port's thread reads every line's verdict this way.
    std::string last;
    std::thread port([&] {
        prolog::ThreadEngine engine;
        prolog::Frame frame;
        term_t text = PL_new_term_ref();
        ASSERT_TRUE(PL_put_chars(text, PL_STRING | REP_UTF8, static_cast<size_t>(-1), "ok on(3)"));
        for (int i = 0; i < kManyTexts; ++i) last = prolog::atomic_text(text);
    });
    port.join();
    EXPECT_EQ(last, "ok on(3)");
}

// The saved state (daemon/prolog/save_state.pl, built with the daemon):
// the build tree starts from it, and only while no source is newer.
TEST(RuntimeState, TheBuildTreeStartsFromItsSavedState) {
    if (std::getenv("INDIGOLOGD_NO_STATE")) GTEST_SKIP() << "INDIGOLOGD_NO_STATE is set";
    if (prolog::Runtime::prolog_dir() != INDIGOLOGD_PROLOG_DIR) GTEST_SKIP() << "another INDIGOLOGD_HOME";
    ASSERT_TRUE(std::filesystem::exists(INDIGOLOGD_STATE_FILE)) << "the build saved no state";
    if (!prolog::Runtime::state_is_current(INDIGOLOGD_STATE_FILE, INDIGOLOGD_PROLOG_DIR))
        GTEST_SKIP() << "a prolog/ file is newer than the build's state (rebuild)";
    const std::string state = prolog::Runtime::state_file();
    ASSERT_EQ(state, INDIGOLOGD_STATE_FILE);
    prolog::Frame frame;
    term_t args = PL_new_term_refs(2);
    PL_put_atom_chars(args, "resource_database");
    static const prolog::Predicate flag("system", "current_prolog_flag", 2);
    ASSERT_TRUE(flag.call(args));
    EXPECT_EQ(prolog::text_of(args + 1, false), state);
    // Everything indigologd.pl loads is there, without loading it again.
    EXPECT_TRUE(call_text("current_predicate(indigologd:load_application/2)"));
    EXPECT_TRUE(call_text("current_predicate(transfinal:trans/4)"));
    EXPECT_TRUE(call_text("current_prolog_flag(autoload, true)"));
}

TEST(RuntimeState, ASourceNewerThanTheStateMeansTheSources) {
    namespace fs = std::filesystem;
    const fs::path dir = fs::temp_directory_path() / ("indigologd_state_test_" + std::to_string(::getpid()));
    fs::remove_all(dir);
    fs::create_directories(dir / "sub");
    const fs::path state = dir / "state";
    const fs::path source = dir / "sub" / "a.pl";
    std::ofstream(source) << "a.\n";
    EXPECT_FALSE(prolog::Runtime::state_is_current(state.string(), dir.string()));  // none yet
    std::ofstream(state) << "";
    EXPECT_FALSE(prolog::Runtime::state_is_current(state.string(), dir.string()));  // empty
    std::ofstream(state) << "saved";
    const auto now = fs::file_time_type::clock::now();
    fs::last_write_time(source, now - std::chrono::hours(1));
    fs::last_write_time(state, now);
    EXPECT_TRUE(prolog::Runtime::state_is_current(state.string(), dir.string()));
    fs::last_write_time(source, now + std::chrono::seconds(5));  // edited after the build
    EXPECT_FALSE(prolog::Runtime::state_is_current(state.string(), dir.string()));
    std::ofstream(dir / "notes.txt") << "x";  // only .pl files count
    fs::last_write_time(source, now - std::chrono::hours(1));
    fs::last_write_time(dir / "notes.txt", now + std::chrono::hours(1));
    EXPECT_TRUE(prolog::Runtime::state_is_current(state.string(), dir.string()));
    fs::remove_all(dir);
}
