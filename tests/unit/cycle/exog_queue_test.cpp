// The exogenous queue: arrival order, a push interrupts the running step,
// requests end a pause and are not queued twice, and a closed queue (the
// run has ended) takes nothing but hands back what was pending.
#include <gtest/gtest.h>

#include <SWI-Prolog.h>

#include <atomic>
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

// Runs spin(Seconds) (cycle_domain.pl); true when it was interrupted.
bool spin_interrupted(const std::string& seconds) {
    try {
        prolog::Frame frame;
        static const prolog::Predicate call("user", "call", 1);
        term_t goal = PL_new_term_ref();
        prolog::parse_term("spin(" + seconds + ")", goal);
        call.call(goal);
    } catch (const prolog::PrologError& error) {
        return error.interrupted();
    }
    return false;
}

// spin(20) as a step; true when it was interrupted.
bool spin_step_interrupted(cycle::ExogQueue& queue, prolog::StepInterrupt& interrupt) {
    if (!queue.begin_step(interrupt)) return false;
    const bool interrupted = spin_interrupted("20");
    queue.end_step(interrupt);
    return interrupted;
}

// spin(Seconds) in the queue's stop-only region (a roll forward).
bool spin_stoppable_interrupted(cycle::ExogQueue& queue, prolog::StepInterrupt& interrupt,
                                const std::string& seconds) {
    queue.begin_stoppable(interrupt);
    const bool interrupted = spin_interrupted(seconds);
    queue.end_stoppable(interrupt);
    return interrupted;
}

// A port thread that pushes `text` after `delay`.
std::thread push_later(cycle::ExogQueue& queue, std::chrono::milliseconds delay, const std::string& text) {
    return std::thread([&queue, delay, text] {
        std::this_thread::sleep_for(delay);
        queue.push(event(text));
    });
}

}  // namespace

TEST(ExogQueue, AnEventDoesNotAbortAStoppableComputation) {
    cycle::ExogQueue queue;
    prolog::StepInterrupt interrupt;
    std::thread port = push_later(queue, std::chrono::milliseconds(20), "e1");
    EXPECT_FALSE(spin_stoppable_interrupted(queue, interrupt, "0.3"));  // ran to its end
    port.join();
    EXPECT_EQ(queue.take_all().size(), 1u);  // and the event is kept
}

TEST(ExogQueue, AStopAbortsAStoppableComputation) {
    cycle::ExogQueue queue;
    prolog::StepInterrupt interrupt;
    std::thread stopper([&] {
        std::this_thread::sleep_for(std::chrono::milliseconds(50));
        queue.notify(true);
    });
    auto started = Clock::now();
    EXPECT_TRUE(spin_stoppable_interrupted(queue, interrupt, "20"));
    EXPECT_LT(Clock::now() - started, std::chrono::seconds(10));
    stopper.join();
}

TEST(ExogQueue, KeepsArrivalOrder) {
    cycle::ExogQueue queue;
    for (int i = 0; i < 100; ++i) queue.push(event("e(" + std::to_string(i) + ")"));
    auto events = queue.take_all();
    ASSERT_EQ(events.size(), 100u);
    for (int i = 0; i < 100; ++i) EXPECT_EQ(events[i].text, "e(" + std::to_string(i) + ")");
    EXPECT_EQ(queue.size(), 0u);
}

TEST(ExogQueue, PushAbortsTheRunningStep) {
    cycle::ExogQueue queue;
    prolog::StepInterrupt interrupt;
    std::thread port = push_later(queue, std::chrono::milliseconds(50), "e1");
    auto started = Clock::now();
    EXPECT_TRUE(spin_step_interrupted(queue, interrupt));
    EXPECT_LT(Clock::now() - started, std::chrono::seconds(10));
    port.join();
    // The next step waits for nothing: the event is there to absorb first.
    EXPECT_FALSE(queue.begin_step(interrupt));
    EXPECT_EQ(queue.take_all().size(), 1u);
}

TEST(ExogQueue, ClosedQueueTakesNothingAndHandsBackWhatWasPending) {
    cycle::ExogQueue queue;
    EXPECT_FALSE(queue.closed());
    EXPECT_TRUE(queue.offer(event("e1")));
    EXPECT_TRUE(queue.offer(event("e2")));
    auto rest = queue.close();
    ASSERT_EQ(rest.size(), 2u);
    EXPECT_EQ(rest[0].text, "e1");
    EXPECT_EQ(rest[1].text, "e2");
    EXPECT_TRUE(queue.closed());
    EXPECT_FALSE(queue.offer(event("e3")));
    queue.push(event("e4"));  // a device's event after the end: dropped with a log line
    EXPECT_EQ(queue.size(), 0u);
}

TEST(ExogQueue, PendingRequestIsNotQueuedTwice) {
    cycle::ExogQueue queue;
    em::ExogEvent debug = event("debug");
    debug.kind = em::ExogEvent::Kind::request;
    EXPECT_TRUE(queue.offer(debug));
    EXPECT_TRUE(queue.offer(event("e1")));
    EXPECT_TRUE(queue.offer(debug));  // answered, but the first one is still pending
    EXPECT_EQ(queue.size(), 2u);
    queue.take_all();
    EXPECT_TRUE(queue.offer(debug));  // served: a new one counts again
    EXPECT_EQ(queue.size(), 1u);
}

TEST(ExogQueue, RequestEndsAHoldButAnEventDoesNot) {
    cycle::ExogQueue queue;
    std::atomic<bool> held_done{false};
    std::atomic<bool> release{false};  // only so that a failing test still ends
    std::thread cycle([&] {
        queue.wait_while([&] { return !release.load(); });  // paused
        held_done = true;
    });
    queue.push(event("e1"));  // an event waits for the resume
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
    EXPECT_FALSE(held_done.load());
    em::ExogEvent halt = event("halt");
    halt.kind = em::ExogEvent::Kind::request;
    queue.push(halt);
    for (int i = 0; i < 1000 && !held_done; ++i) std::this_thread::sleep_for(std::chrono::milliseconds(5));
    EXPECT_TRUE(held_done.load());
    release = true;
    queue.notify();
    cycle.join();
}

TEST(ExogQueue, StepStartsWhenNothingIsPending) {
    cycle::ExogQueue queue;
    prolog::StepInterrupt interrupt;
    EXPECT_TRUE(queue.begin_step(interrupt));
    queue.end_step(interrupt);
}
