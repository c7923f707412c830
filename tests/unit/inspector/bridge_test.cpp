// The daemon's backend of the inspector with the real Prolog reader: an
// event posted to /api/exog gets exactly the reply the exogenous port gives
// the same line, and lands in the same queue; control requests reach the
// cycle as the port's do; `step` asks for one step.
#include "cycle/inspector_bridge.hpp"
#include "cycle/exog_queue.hpp"
#include "cycle/inspector_feed.hpp"
#include "prolog/frame.hpp"
#include "prolog/predicate.hpp"
#include "prolog/terms.hpp"
#include "prolog/runtime.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <fstream>
#include <thread>

namespace indigologd::cycle {
namespace {

class PrologDomain : public ::testing::Environment {
public:
    void SetUp() override {
        prolog::Runtime::initialize("unit_inspector");
        const std::string path = std::string(TEST_BINARY_DIR) + "/inspector_bridge_domain_" + std::to_string(::getpid()) + ".pl";  // one per test process: ctest runs them side by side
        std::ofstream(path) << "exog_action(on(N)) :- integer(N).\n"
                               "exog_action(heat).\n"
                               "prim_fluent(lamp).\n"
                               "initially(lamp, off).\n"
                               "prim_action(flip).\n"
                               "poss(flip, true).\n"
                               "causes_val(flip, lamp, on, true).\n";
        prolog::Runtime::load_user_files({path});
        std::remove(path.c_str());
    }
};
const auto* const g_domain = ::testing::AddGlobalTestEnvironment(new PrologDomain);

class Control : public CycleControl {
public:
    void pause() override { ++pauses; }
    void resume() override { ++resumes; }
    void step_once() override { ++steps; }
    CycleStatus status() const override {
        CycleStatus s;
        s.history_length = 7;
        s.paused = true;
        s.last_actions = {"heat"};
        return s;
    }
    void release_held_action() override { ++releases; }
    int pauses = 0, resumes = 0, steps = 0, releases = 0;
};

// Each handler is called by one thread: the port's on one, the inspector's
// on another, as in the daemon.
std::string on_thread(const std::function<std::string()>& call) {
    std::string out;
    std::thread([&] { out = call(); }).join();
    return out;
}

TEST(InspectorBridge, SameRepliesAsThePort) {
    ExogQueue queue;
    Control control;
    ExogPortHandler port(queue, control, prolog::Runtime::prolog_dir());
    ExogPortHandler own(queue, control, prolog::Runtime::prolog_dir());
    InspectorBridge bridge(own, control, queue);
    const std::vector<std::string> lines = {"on(3)", "on( 4 ).", "heat", "fly(me).", "on(X)", "",
                                            "{\"exog\":\"on(5)\"}", "\xff\xfe", "on(1). on(2)."};
    for (const std::string& line : lines) {
        const std::string by_port = on_thread([&] { return port.handle_line(line, std::chrono::steady_clock::now()); });
        const std::string by_bridge = on_thread([&] { return bridge.exog(line); });
        // The port's session unwraps JSON and refuses bad UTF-8 before the
        // handler: the bridge does the same, so compare with that.
        if (line.front() == '{') {
            EXPECT_EQ(by_bridge, "ok on(5)");
        } else if (line == "\xff\xfe") {
            EXPECT_EQ(by_bridge, "error line is not valid UTF-8");
        } else {
            EXPECT_EQ(by_bridge, by_port) << line;
        }
    }
    // Every accepted event is in the queue twice (once from each path), in order.
    std::vector<std::string> queued;
    for (const auto& event : queue.take_all()) queued.push_back(event.text + "/" + event.source);
    EXPECT_EQ(queued, (std::vector<std::string>{"on(3)/port", "on(3)/port", "on(4)/port", "on(4)/port",
                                                "heat/port", "heat/port", "on(5)/port"}));
}

TEST(InspectorBridge, ControlRequests) {
    ExogQueue queue;
    Control control;
    ExogPortHandler own(queue, control, prolog::Runtime::prolog_dir());
    InspectorBridge bridge(own, control, queue);
    EXPECT_EQ(on_thread([&] { return bridge.control("pause"); }), "ok pause");
    EXPECT_EQ(on_thread([&] { return bridge.control("resume"); }), "ok resume");
    EXPECT_EQ(on_thread([&] { return bridge.control("step"); }), "ok step");
    EXPECT_EQ(on_thread([&] { return bridge.control("halt"); }), "ok halt");
    EXPECT_EQ(control.pauses, 1);
    EXPECT_EQ(control.resumes, 1);
    EXPECT_EQ(control.steps, 1);
    EXPECT_EQ(control.releases, 1);  // as the port's halt: a held action is let go
    const auto events = queue.take_all();
    ASSERT_EQ(events.size(), 1u);
    EXPECT_EQ(events[0].kind, em::ExogEvent::Kind::request);
    EXPECT_EQ(events[0].text, "halt");
    const inspector::LiveStatus live = bridge.live();
    EXPECT_EQ(live.history_length, 7);
    EXPECT_TRUE(live.paused);
    EXPECT_EQ(live.last_actions, std::vector<std::string>{"heat"});
    // Once the run has ended, as the port says.
    queue.close();
    EXPECT_EQ(on_thread([&] { return bridge.exog("on(1)"); }), "error the run has ended");
    EXPECT_EQ(on_thread([&] { return bridge.control("step"); }), "error the run has ended");
}

class NoBackend : public inspector::InspectorBackend {
public:
    inspector::LiveStatus live() const override { return {}; }
    std::string exog(std::string_view) override { return "error no"; }
    std::string control(std::string_view) override { return "error no"; }
};

// What the cycle publishes: the program's text and the fluents as the
// trace's debug records have them, kept per history length.
TEST(InspectorFeed, PublishesProgramAndFluents) {
    prolog::Frame frame;
    const prolog::Predicate initialize("projector", "initializeDB", 0);
    ASSERT_TRUE(initialize.call(0));
    NoBackend backend;
    inspector::Inspector inspector(inspector::HttpServerConfig{}, backend);
    InspectorFeed feed(inspector);
    term_t program = PL_new_term_ref();
    term_t history = PL_new_term_ref();
    prolog::parse_term("[flip, ?(lamp = on)]", program);
    PL_put_nil(history);
    feed.step_started();
    feed.step_ended(true);
    feed.publish(program, history, 0, true);
    auto snapshot = inspector.board().latest();
    ASSERT_TRUE(snapshot);
    EXPECT_EQ(snapshot->program, "[flip,?(lamp=on)]");
    EXPECT_EQ(snapshot->steps, 1);
    ASSERT_TRUE(snapshot->fluents);
    EXPECT_EQ(snapshot->fluents->dump(), R"({"lamp":"off"})");

    prolog::parse_term("[?(lamp = on)]", program);
    prolog::parse_term("[flip]", history);
    feed.publish(program, history, 1, true);
    snapshot = inspector.board().latest();
    EXPECT_EQ(snapshot->history_length, 1);
    EXPECT_EQ(snapshot->fluents->dump(), R"({"lamp":"on"})");
    ASSERT_TRUE(inspector.board().fluents_at(0));
    EXPECT_EQ((*inspector.board().fluents_at(0)->fluents)["lamp"], "off");
    EXPECT_EQ((*inspector.board().fluents_at(1)->fluents)["lamp"], "on");
}

}  // namespace
}  // namespace indigologd::cycle
