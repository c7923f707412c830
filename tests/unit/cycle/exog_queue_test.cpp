// The exogenous queue: arrival order, and the announce/settle handshake that
// lets a step unwind while the port is still checking a line.
#include <gtest/gtest.h>

#include <SWI-Prolog.h>

#include <chrono>
#include <thread>

#include "cycle/exog_queue.hpp"
#include "prolog/frame.hpp"
#include "prolog/predicate.hpp"
#include "prolog/prolog_error.hpp"
#include "prolog/step_interrupt.hpp"
#include "prolog/terms.hpp"

using namespace indigologd;
using Clock = std::chrono::steady_clock;

namespace {

em::ExogEvent event(const std::string& text) {
    em::ExogEvent e;
    e.text = text;
    e.source = "test";
    return e;
}

// Runs spin(20) (cycle_domain.pl) as a step; true when it was interrupted.
bool spin_step_interrupted(cycle::ExogQueue& queue, prolog::StepInterrupt& interrupt) {
    if (!queue.begin_step(interrupt)) return false;
    bool interrupted = false;
    try {
        prolog::Frame frame;
        static const prolog::Predicate call("user", "call", 1);
        term_t goal = PL_new_term_ref();
        prolog::parse_term("spin(20)", goal);
        call.call(goal);
    } catch (const prolog::PrologError& error) {
        interrupted = error.interrupted();
    }
    queue.end_step(interrupt);
    return interrupted;
}

}  // namespace

TEST(ExogQueue, KeepsArrivalOrder) {
    cycle::ExogQueue queue;
    for (int i = 0; i < 100; ++i) queue.push(event("e(" + std::to_string(i) + ")"));
    auto events = queue.take_all();
    ASSERT_EQ(events.size(), 100u);
    for (int i = 0; i < 100; ++i) EXPECT_EQ(events[i].text, "e(" + std::to_string(i) + ")");
    EXPECT_EQ(queue.size(), 0u);
}

TEST(ExogQueue, AnnounceAbortsTheRunningStep) {
    cycle::ExogQueue queue;
    prolog::StepInterrupt interrupt;
    std::thread port([&] {
        std::this_thread::sleep_for(std::chrono::milliseconds(50));
        queue.announce();  // the line is still being checked
        std::this_thread::sleep_for(std::chrono::milliseconds(5));
        queue.push(event("e1"));
        queue.settle();
    });
    auto started = Clock::now();
    EXPECT_TRUE(spin_step_interrupted(queue, interrupt));
    EXPECT_LT(Clock::now() - started, std::chrono::seconds(10));
    port.join();
    // The next step waits for nothing: the event is there to absorb first.
    EXPECT_FALSE(queue.begin_step(interrupt));
    EXPECT_EQ(queue.take_all().size(), 1u);
}

TEST(ExogQueue, StepWaitsBrieflyForAnAnnouncedLine) {
    cycle::ExogQueue queue;
    prolog::StepInterrupt interrupt;
    queue.announce();
    std::thread port([&] {
        std::this_thread::sleep_for(std::chrono::microseconds(200));
        queue.push(event("e1"));
        queue.settle();
    });
    // The verdict comes within the wait: absorb the event, do not start a step.
    EXPECT_FALSE(queue.begin_step(interrupt));
    port.join();
    EXPECT_EQ(queue.take_all().size(), 1u);
}

TEST(ExogQueue, RejectedLineLetsTheStepStart) {
    cycle::ExogQueue queue;
    prolog::StepInterrupt interrupt;
    queue.announce();
    queue.settle();  // rejected: nothing pushed
    EXPECT_TRUE(queue.begin_step(interrupt));
    queue.end_step(interrupt);
}

TEST(ExogQueue, AnUnsettledAnnouncementDelaysAStepOnlyBriefly) {
    cycle::ExogQueue queue;
    prolog::StepInterrupt interrupt;
    queue.announce();  // its check never ends (within this test)
    auto started = Clock::now();
    EXPECT_TRUE(queue.begin_step(interrupt));
    queue.end_step(interrupt);
    EXPECT_LT(Clock::now() - started, std::chrono::milliseconds(500));
    queue.settle();
}
