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
    RunResult run_program(const std::string& program, std::function<void(cycle::Cycle&, cycle::ExogQueue&)> during = {}) {
        RunResult result;
        {
            trace::TraceWriter trace(trace_path_);
            cycle::ExogQueue queue;
            cycle::Cycle cycle(device_, trace, queue);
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
    EXPECT_TRUE(contains(r.trace, R"j("fluents":["count-1")j")) << r.trace;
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
