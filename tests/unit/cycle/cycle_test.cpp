// The cycle against the real embedded Prolog and a small legacy domain: each
// system action, sensing, failure, waiting, pausing and interruption.
#include <gtest/gtest.h>

#include <chrono>
#include <fstream>
#include <mutex>
#include <sstream>
#include <thread>

#include "../support/prolog_environment.hpp"
#include "cycle/cycle.hpp"
#include "cycle/exog_queue.hpp"
#include "em/internal_device.hpp"
#include "trace/trace_writer.hpp"

using namespace indigologd;
using indigologd::testing::source_path;

namespace {

::testing::Environment* const prolog_env =
    ::testing::AddGlobalTestEnvironment(new indigologd::testing::PrologEnvironment(
        {source_path("tests/unit/cycle/cycle_domain.pl")}));

// The internal device, with a record of what it was asked to execute.
class RecordingDevice : public em::ActionExecutor {
public:
    em::ActionOutcome execute(const em::ActionOrder& order) override {
        {
            std::lock_guard<std::mutex> lock(mutex_);
            executed_ += (executed_.empty() ? "" : " ") + order.action;
        }
        return device_.execute(order);
    }
    std::string executed() {
        std::lock_guard<std::mutex> lock(mutex_);
        return executed_;
    }
    em::InternalDevice device_;

private:
    std::mutex mutex_;
    std::string executed_;
};

std::string read_file(const std::string& path) {
    std::ifstream in(path);
    std::stringstream out;
    out << in.rdbuf();
    return out.str();
}

struct RunResult {
    cycle::RunStatus status;
    std::string executed;
    std::string trace;
};

class CycleTest : public ::testing::Test {
protected:
    void SetUp() override {
        trace_path_ = std::string(TEST_BINARY_DIR) + "/cycle_test_" +
                      ::testing::UnitTest::GetInstance()->current_test_info()->name() + ".jsonl";
        std::remove(trace_path_.c_str());
    }

    // Runs `program` (text); `during` runs on another thread meanwhile.
    // `finished` is the cycle's on_finished hook.
    RunResult run_program(const std::string& program, std::function<void(cycle::Cycle&, cycle::ExogQueue&)> during = {},
                          std::function<void()> finished = {}) {
        RunResult result;
        {
            trace::TraceWriter trace(trace_path_);
            cycle::ExogQueue queue;
            cycle::Cycle cycle(device_, trace, queue);
            if (finished) cycle.on_finished(finished);
            std::thread helper;
            if (during) helper = std::thread([&] { during(cycle, queue); });
            cycle::CycleOptions options;
            options.program = program;
            result.status = cycle.run(options);
            if (helper.joinable()) helper.join();
        }
        result.executed = device_.executed();
        result.trace = read_file(trace_path_);
        return result;
    }

    static void push(cycle::ExogQueue& queue, const std::string& term) {
        em::ExogEvent event;
        event.text = term;
        event.source = "test";
        queue.push(event);
    }

    RecordingDevice device_;
    std::string trace_path_;
};

bool contains(const std::string& text, const std::string& part) {
    return text.find(part) != std::string::npos;
}

}  // namespace

TEST_F(CycleTest, MainProgramRunsToFinal) {
    RunResult r = run_program("");
    EXPECT_EQ(r.status, cycle::RunStatus::final);
    EXPECT_EQ(r.executed, "a b");
    EXPECT_TRUE(contains(r.trace, R"j("kind":"action","term":"a","device":"internal","n":1)j")) << r.trace;
    EXPECT_TRUE(contains(r.trace, R"j("kind":"end","term":"[]","status":"final","history_length":2)j"))
        << r.trace;
}

TEST_F(CycleTest, ProgramThatCannotMoveFails) {
    RunResult r = run_program("[a, ?(false), b]");
    EXPECT_EQ(r.status, cycle::RunStatus::failed);
    EXPECT_EQ(r.executed, "a");
    EXPECT_TRUE(contains(r.trace, R"j("status":"failed")j"));
}

TEST_F(CycleTest, SimulatedActionIsNotExecuted) {
    RunResult r = run_program("[sim(a), b]");
    EXPECT_EQ(r.status, cycle::RunStatus::final);
    EXPECT_EQ(r.executed, "b");
    EXPECT_TRUE(contains(r.trace, R"j("kind":"system","term":"sim(a)")j"));
}

TEST_F(CycleTest, HaltExecEndsCleanly) {
    RunResult r = run_program("[a, halt_exec, b]");
    EXPECT_EQ(r.status, cycle::RunStatus::final);
    EXPECT_EQ(r.executed, "a");
}

TEST_F(CycleTest, AbortExecEndsInFailure) {
    RunResult r = run_program("[a, abort_exec, b]");
    EXPECT_EQ(r.status, cycle::RunStatus::failed);
    EXPECT_EQ(r.executed, "a");
}

TEST_F(CycleTest, StopInterruptsStaysInTheHistory) {
    RunResult r = run_program("[stop_interrupts, a]");
    EXPECT_EQ(r.status, cycle::RunStatus::final);
    EXPECT_EQ(r.executed, "a");
    EXPECT_TRUE(contains(r.trace, R"j("kind":"system","term":"stop_interrupts")j"));
    EXPECT_TRUE(contains(r.trace, R"j("history_length":2)j")) << r.trace;
}

TEST_F(CycleTest, DebugExecWritesASnapshot) {
    RunResult r = run_program("[a, debug_exec, b]");
    EXPECT_EQ(r.status, cycle::RunStatus::final);
    EXPECT_EQ(r.executed, "a b");
    EXPECT_TRUE(contains(r.trace, R"j("kind":"debug")j")) << r.trace;
    // The fluents' values after a: count was incremented once.
    EXPECT_TRUE(contains(r.trace, R"j("fluents":{"count":"1")j")) << r.trace;
    EXPECT_TRUE(contains(r.trace, R"j("program":"[b]")j")) << r.trace;
}

TEST_F(CycleTest, ResetExecRestartsMain) {
    RunResult r = run_program("[b, reset_exec, b]");
    EXPECT_EQ(r.status, cycle::RunStatus::final);
    EXPECT_EQ(r.executed, "b a b");
}

TEST_F(CycleTest, SensingOutcomeEntersTheHistory) {
    device_.device_.add_outcome("look", "yes");
    RunResult r = run_program("[look, if(seen = yes, a, b)]");
    EXPECT_EQ(r.status, cycle::RunStatus::final);
    EXPECT_EQ(r.executed, "look a");
    EXPECT_TRUE(contains(r.trace, R"j("term":"look","device":"internal","n":1,"outcome":"yes")j")) << r.trace;
}

TEST_F(CycleTest, FailedActionPutsFailedAndAbortInTheHistory) {
    // No scripted outcome: the internal device fails the sensing action.
    RunResult r = run_program("prioritized_interrupts([interrupt(true, [look, a, b])])");
    EXPECT_EQ(r.status, cycle::RunStatus::failed) << r.trace;
    EXPECT_EQ(r.executed, "look");
    EXPECT_TRUE(contains(r.trace, R"j("kind":"exog","term":"failed(look)","source":"internal")j")) << r.trace;
    EXPECT_TRUE(contains(r.trace, R"j("kind":"exog","term":"abort","source":"internal")j")) << r.trace;
}

TEST_F(CycleTest, WaitBlocksUntilAnExogenousEvent) {
    RunResult r = run_program("[wait, if(haveExecuted(e1), a, b)]", [](cycle::Cycle& cycle, cycle::ExogQueue& queue) {
        // Wait until the cycle is idle in `wait`, then send the event.
        for (int i = 0; i < 400 && !cycle.status().waiting; ++i)
            std::this_thread::sleep_for(std::chrono::milliseconds(5));
        EXPECT_TRUE(cycle.status().waiting);
        push(queue, "e1");
    });
    EXPECT_EQ(r.status, cycle::RunStatus::final);
    EXPECT_EQ(r.executed, "a");
    EXPECT_TRUE(contains(r.trace, R"j("kind":"system","term":"wait")j"));
    EXPECT_TRUE(contains(r.trace, R"j("kind":"exog","term":"e1","source":"test")j"));
}

TEST_F(CycleTest, PendingEventsEnterTheHistoryInArrivalOrder) {
    RunResult r = run_program("[while(neg(haveExecuted(e2)), wait), a]", [](cycle::Cycle&, cycle::ExogQueue& queue) {
        push(queue, "e1");
        push(queue, "e2");
    });
    EXPECT_EQ(r.status, cycle::RunStatus::final);
    auto first = r.trace.find(R"j("term":"e1")j");
    auto second = r.trace.find(R"j("term":"e2")j");
    ASSERT_NE(first, std::string::npos);
    ASSERT_NE(second, std::string::npos);
    EXPECT_LT(first, second);
}

TEST_F(CycleTest, ExogenousEventInterruptsALongStep) {
    // Without the interrupt the step would spin for 20 s and then do b.
    auto started = std::chrono::steady_clock::now();
    RunResult r = run_program("ndet([?(haveExecuted(e1)), a], [?(spin(20)), b])",
                [](cycle::Cycle& cycle, cycle::ExogQueue& queue) {
                    for (int i = 0; i < 400 && !cycle.status().computing_step; ++i)
                        std::this_thread::sleep_for(std::chrono::milliseconds(5));
                    std::this_thread::sleep_for(std::chrono::milliseconds(100));
                    push(queue, "e1");
                });
    EXPECT_EQ(r.status, cycle::RunStatus::final);
    EXPECT_EQ(r.executed, "a");
    EXPECT_LT(std::chrono::steady_clock::now() - started, std::chrono::seconds(15));
}

TEST_F(CycleTest, BreakExecPausesUntilResumed) {
    RunResult r = run_program("[break_exec, a]", [](cycle::Cycle& cycle, cycle::ExogQueue&) {
        for (int i = 0; i < 400 && !cycle.status().paused; ++i)
            std::this_thread::sleep_for(std::chrono::milliseconds(5));
        EXPECT_TRUE(cycle.status().paused);
        EXPECT_EQ(cycle.status().history_length, 0);
        cycle.resume();
    });
    EXPECT_EQ(r.status, cycle::RunStatus::final);
    EXPECT_EQ(r.executed, "a");
    // The trace says when the pause took effect and when it ended.
    const auto pause = r.trace.find(R"j("kind":"pause")j"), resume = r.trace.find(R"j("kind":"resume")j");
    ASSERT_NE(pause, std::string::npos) << r.trace;
    ASSERT_NE(resume, std::string::npos) << r.trace;
    EXPECT_LT(pause, resume);
    EXPECT_LT(resume, r.trace.find(R"j("kind":"action","term":"a")j")) << r.trace;
}

TEST_F(CycleTest, StopRequestEndsAWaitingRun) {
    RunResult r = run_program("[wait, a]", [](cycle::Cycle& cycle, cycle::ExogQueue&) {
        std::this_thread::sleep_for(std::chrono::milliseconds(100));
        cycle.request_stop();
    });
    EXPECT_EQ(r.status, cycle::RunStatus::halted);
    EXPECT_EQ(r.executed, "");
    EXPECT_TRUE(contains(r.trace, R"j("status":"halted")j"));
}

TEST_F(CycleTest, UnknownDeviceCodeIsDroppedNotFatal) {
    RunResult r = run_program("[while(neg(haveExecuted(e1)), wait), a]", [](cycle::Cycle&, cycle::ExogQueue& queue) {
        em::ExogEvent bad;
        bad.kind = em::ExogEvent::Kind::device_code;
        bad.text = "no_such_code(1)";
        bad.source = "dev";
        queue.push(bad);
        push(queue, "e1");
    });
    EXPECT_EQ(r.status, cycle::RunStatus::final);
    EXPECT_EQ(r.executed, "a");
    EXPECT_FALSE(contains(r.trace, R"j("kind":"exog","term":"no_such_code)j")) << r.trace;
}

namespace {

void request(cycle::ExogQueue& queue, const std::string& name) {
    em::ExogEvent event;
    event.kind = em::ExogEvent::Kind::request;
    event.text = name;
    event.source = "port";
    queue.push(event);
}

// Polls `done` for up to 2 s.
bool eventually(const std::function<bool()>& done) {
    for (int i = 0; i < 400; ++i) {
        if (done()) return true;
        std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    return done();
}

std::size_t occurrences(const std::string& text, const std::string& part) {
    std::size_t n = 0;
    for (auto at = text.find(part); at != std::string::npos; at = text.find(part, at + 1)) ++n;
    return n;
}

}  // namespace

TEST_F(CycleTest, HaltRequestEndsAProgramWithoutInterruptsWhileAStepIsComputed) {
    auto started = std::chrono::steady_clock::now();
    RunResult r = run_program("[?(spin(20)), a]", [](cycle::Cycle& cycle, cycle::ExogQueue& queue) {
        EXPECT_TRUE(eventually([&] { return cycle.status().computing_step; }));
        request(queue, "halt");
    });
    EXPECT_EQ(r.status, cycle::RunStatus::halted);
    EXPECT_EQ(r.executed, "");
    EXPECT_LT(std::chrono::steady_clock::now() - started, std::chrono::seconds(15));
    EXPECT_TRUE(contains(r.trace, R"j("kind":"exog","term":"halt","source":"port")j")) << r.trace;
    EXPECT_TRUE(contains(r.trace, R"j("status":"halted")j")) << r.trace;
}

TEST_F(CycleTest, HaltRequestEndsAPausedRun) {
    RunResult r = run_program("[break_exec, a]", [](cycle::Cycle& cycle, cycle::ExogQueue& queue) {
        EXPECT_TRUE(eventually([&] { return cycle.status().paused; }));
        push(queue, "e1");  // an event does not end the pause
        std::this_thread::sleep_for(std::chrono::milliseconds(50));
        EXPECT_EQ(cycle.status().pending_events, 1u);
        request(queue, "halt");
    });
    EXPECT_EQ(r.status, cycle::RunStatus::halted);
    EXPECT_EQ(r.executed, "");
    // Both were accepted: both are in the history, in order, before the end.
    auto e1 = r.trace.find(R"j("term":"e1")j");
    auto halt = r.trace.find(R"j("term":"halt")j");
    ASSERT_NE(e1, std::string::npos) << r.trace;
    ASSERT_NE(halt, std::string::npos) << r.trace;
    EXPECT_LT(e1, halt);
}

TEST_F(CycleTest, AbortRequestFailsAProgramWithoutInterrupts) {
    RunResult r = run_program("[?(spin(20)), a]", [](cycle::Cycle& cycle, cycle::ExogQueue& queue) {
        EXPECT_TRUE(eventually([&] { return cycle.status().computing_step; }));
        request(queue, "abort");
    });
    EXPECT_EQ(r.status, cycle::RunStatus::failed);
    EXPECT_EQ(r.executed, "");
    EXPECT_TRUE(contains(r.trace, R"j("kind":"exog","term":"abort","source":"port")j")) << r.trace;
}

TEST_F(CycleTest, AbortRequestEndsAPause) {
    RunResult r = run_program("[break_exec, a]", [](cycle::Cycle& cycle, cycle::ExogQueue& queue) {
        EXPECT_TRUE(eventually([&] { return cycle.status().paused; }));
        request(queue, "abort");
    });
    EXPECT_EQ(r.status, cycle::RunStatus::failed);
    EXPECT_EQ(r.executed, "");
}

TEST_F(CycleTest, DebugRequestWhilePausedWritesASnapshotAndStaysPaused) {
    std::string trace_path = trace_path_;
    RunResult r = run_program("[a, break_exec, b]", [&](cycle::Cycle& cycle, cycle::ExogQueue& queue) {
        EXPECT_TRUE(eventually([&] { return cycle.status().paused; }));
        request(queue, "debug");
        EXPECT_TRUE(eventually([&] { return contains(read_file(trace_path), R"j("kind":"debug")j"); }));
        EXPECT_TRUE(cycle.status().paused);
        EXPECT_EQ(device_.executed(), "a");
        cycle.resume();
    });
    EXPECT_EQ(r.status, cycle::RunStatus::final);
    EXPECT_EQ(r.executed, "a b");
    EXPECT_TRUE(contains(r.trace, R"j("program":"[b]")j")) << r.trace;
    EXPECT_FALSE(contains(r.trace, R"j("kind":"exog","term":"debug")j")) << r.trace;
}

TEST_F(CycleTest, DebugRequestDoesNotEndAWait) {
    std::string trace_path = trace_path_;
    RunResult r = run_program("[wait, if(haveExecuted(e1), a, b)]", [&](cycle::Cycle& cycle, cycle::ExogQueue& queue) {
        EXPECT_TRUE(eventually([&] { return cycle.status().waiting; }));
        request(queue, "debug");
        EXPECT_TRUE(eventually([&] { return contains(read_file(trace_path), R"j("kind":"debug")j"); }));
        EXPECT_TRUE(cycle.status().waiting);
        push(queue, "e1");
    });
    EXPECT_EQ(r.status, cycle::RunStatus::final);
    EXPECT_EQ(r.executed, "a");
}

TEST_F(CycleTest, EveryEventTakenBeforeTheEndIsInTheHistory) {
    // Events offered every half millisecond while a short program runs:
    // each one the queue took (the port would have answered `ok`) is in the
    // trace, before the end record; after the end none is taken.
    long taken = 0;
    RunResult r = run_program("[wait, a, b, a, b, a, b]", [&](cycle::Cycle&, cycle::ExogQueue& queue) {
        for (int i = 0; i < 100000; ++i) {  // 50 s at most: the run ends long before
            em::ExogEvent event;
            event.text = "e1";
            event.source = "test";
            if (!queue.offer(event)) break;
            ++taken;
            std::this_thread::sleep_for(std::chrono::microseconds(500));
        }
        EXPECT_TRUE(queue.closed());
    }, [] {
        // The end takes a while (devices are stopped here): events offered
        // meanwhile are refused, never taken and lost.
        std::this_thread::sleep_for(std::chrono::milliseconds(50));
    });
    EXPECT_EQ(r.status, cycle::RunStatus::final);
    EXPECT_GT(taken, 0);
    EXPECT_EQ(occurrences(r.trace, R"j("kind":"exog","term":"e1")j"), static_cast<std::size_t>(taken));
    auto end = r.trace.find(R"j("kind":"end")j");
    ASSERT_NE(end, std::string::npos);
    EXPECT_GT(end, r.trace.rfind(R"j("kind":"exog")j"));
}

TEST_F(CycleTest, ProgramWithSystemInterruptsObeysAHaltRequestItselfEvenWhenPaused) {
    RunResult r = run_program("prioritized_interrupts([interrupt(true, [a, break_exec, b])])",
                              [](cycle::Cycle& cycle, cycle::ExogQueue& queue) {
                                  EXPECT_TRUE(eventually([&] { return cycle.status().paused; }));
                                  request(queue, "halt");
                              });
    EXPECT_EQ(r.status, cycle::RunStatus::final) << r.trace;  // by its halt_exec, as ever
    EXPECT_EQ(r.executed, "a");
    EXPECT_TRUE(contains(r.trace, R"j("kind":"exog","term":"halt","source":"port")j")) << r.trace;
    EXPECT_TRUE(contains(r.trace, R"j("kind":"system","term":"halt_exec")j")) << r.trace;
}

TEST_F(CycleTest, ProgramWithSystemInterruptsObeysAnAbortRequestItself) {
    RunResult r = run_program("prioritized_interrupts([interrupt(true, [?(spin(20)), a])])",
                              [](cycle::Cycle& cycle, cycle::ExogQueue& queue) {
                                  EXPECT_TRUE(eventually([&] { return cycle.status().computing_step; }));
                                  request(queue, "abort");
                              });
    EXPECT_EQ(r.status, cycle::RunStatus::failed) << r.trace;
    EXPECT_EQ(r.executed, "");
    EXPECT_TRUE(contains(r.trace, R"j("kind":"system","term":"abort_exec")j")) << r.trace;
}

TEST_F(CycleTest, ProgramWithSystemInterruptsGetsTheDebugRequestInItsHistory) {
    RunResult r = run_program("prioritized_interrupts([interrupt(neg(haveExecuted(e1)), wait), interrupt(true, [a, halt_exec])])",
                              [](cycle::Cycle& cycle, cycle::ExogQueue& queue) {
                                  EXPECT_TRUE(eventually([&] { return cycle.status().waiting; }));
                                  request(queue, "debug");
                                  EXPECT_TRUE(eventually([&] { return cycle.status().waiting; }));
                                  push(queue, "e1");
                              });
    EXPECT_EQ(r.status, cycle::RunStatus::final) << r.trace;
    EXPECT_EQ(r.executed, "a");
    EXPECT_TRUE(contains(r.trace, R"j("kind":"system","term":"debug_exec")j")) << r.trace;
    EXPECT_EQ(occurrences(r.trace, R"j("kind":"debug")j"), 1u) << r.trace;
}
