// The inspector's API answered without sockets: JSON shapes, the status
// words, history and fluents queries, events and control requests, and the
// refusals (400, 403, 404, 405).
#include "inspector/api_router.hpp"

#include <gtest/gtest.h>

#include "fake_backend.hpp"

namespace indigologd::inspector {
namespace {

using json = nlohmann::json;
using test::FakeBackend;

std::shared_ptr<const Snapshot> snapshot(long length, json fluents, long seq, std::string program = "[a,b]") {
    auto s = std::make_shared<Snapshot>();
    s->program = std::move(program);
    s->history_length = length;
    s->fluents = std::make_shared<const nlohmann::ordered_json>(nlohmann::ordered_json::parse(fluents.dump()));
    s->step_elapsed_ms = 1.25;
    s->steps = 3;
    s->trace_seq = seq;
    return s;
}

class ApiRouterTest : public ::testing::Test {
protected:
    HttpResponse get(const std::string& target) const { return router_.handle({"GET", target, "127.0.0.1:8080", "", ""}); }
    HttpResponse post(const std::string& target, const std::string& body, const std::string& origin = "") const {
        return router_.handle({"POST", target, "127.0.0.1:8080", origin, body});
    }
    static json body_of(const HttpResponse& response) { return json::parse(response.body); }

    SnapshotBoard board_{3};
    RecordRing ring_{5};
    DeviceTable devices_;
    FakeBackend backend_;
    ApiRouter router_{board_, ring_, devices_, backend_};
};

TEST_F(ApiRouterTest, StateHasTheDocumentedShape) {
    devices_.update("internal", "ready");
    devices_.update("elevator", "connected", "2026-12-21T10:00:00.000Z");
    board_.publish(snapshot(4, {{"light(hall)", "on"}, {"switched", "1"}}, 9, "[switch_on(hall),wait]"));
    backend_.status.history_length = 4;
    backend_.status.last_actions = {"switch_on(hall)", "press(hall)"};
    const HttpResponse response = get("/api/state");
    EXPECT_EQ(response.status, 200);
    EXPECT_EQ(response.content_type, "application/json");
    const json state = body_of(response);
    EXPECT_EQ(state["status"], "running");
    EXPECT_EQ(state["program"], "[switch_on(hall),wait]");
    EXPECT_EQ(state["history_length"], 4);
    ASSERT_TRUE(state["fluents"].is_object());
    EXPECT_EQ(state["fluents"]["light(hall)"], "on");
    EXPECT_EQ(state["fluents"]["switched"], "1");
    ASSERT_TRUE(state["devices"].is_array());
    ASSERT_EQ(state["devices"].size(), 2u);
    EXPECT_EQ(state["devices"][1]["name"], "elevator");
    EXPECT_EQ(state["devices"][1]["status"], "connected");
    ASSERT_TRUE(state["step"].is_object());
    EXPECT_DOUBLE_EQ(state["step"]["elapsed_ms"].get<double>(), 1.25);
    EXPECT_EQ(state["step"]["computing"], false);
    EXPECT_EQ(state["step"]["count"], 3);
    EXPECT_EQ(state["last_actions"], json({"switch_on(hall)", "press(hall)"}));
}

TEST_F(ApiRouterTest, StatusWordsFollowTheCycle) {
    EXPECT_EQ(body_of(get("/api/state"))["status"], "starting");  // nothing published yet
    board_.publish(snapshot(0, json::object(), 1));
    EXPECT_EQ(body_of(get("/api/state"))["status"], "running");
    backend_.status.waiting = true;
    EXPECT_EQ(body_of(get("/api/state"))["status"], "waiting");
    backend_.status.paused = true;
    EXPECT_EQ(body_of(get("/api/state"))["status"], "paused");
    board_.step_started();
    EXPECT_EQ(body_of(get("/api/state"))["step"]["computing"], true);
    board_.step_ended();
    board_.set_ended("halted");
    EXPECT_EQ(body_of(get("/api/state"))["status"], "halted");
}

TEST_F(ApiRouterTest, HistoryFromASeqWithWhatTheRingStillKeeps) {
    for (long seq = 1; seq <= 7; ++seq)
        ring_.append(seq, "{\"seq\":" + std::to_string(seq) + ",\"kind\":\"action\",\"term\":\"a\"}");
    json page = body_of(get("/api/history?from=5"));
    EXPECT_EQ(page["first_kept"], 3);  // a ring of 5
    EXPECT_EQ(page["last"], 7);
    EXPECT_EQ(page["truncated"], false);
    ASSERT_EQ(page["records"].size(), 3u);
    EXPECT_EQ(page["records"][0]["seq"], 5);
    EXPECT_EQ(page["records"][2]["seq"], 7);
    page = body_of(get("/api/history?from=1"));
    EXPECT_EQ(page["truncated"], true);
    EXPECT_EQ(page["records"].size(), 5u);
    page = body_of(get("/api/history?from=4&limit=2"));
    EXPECT_EQ(page["records"].size(), 2u);
    EXPECT_EQ(page["more"], true);
    EXPECT_EQ(body_of(get("/api/history?from=8"))["records"].size(), 0u);
    EXPECT_EQ(body_of(get("/api/history"))["records"].size(), 5u);  // from 1 by default
}

TEST_F(ApiRouterTest, BadQueriesAre400) {
    for (const char* target : {"/api/history?from=x", "/api/history?from=-1", "/api/history?limit=0",
                               "/api/history?from=", "/api/fluents?at=abc", "/api/fluents?at=1.5",
                               "/api/stream?from=no"}) {
        const HttpResponse response = get(target);
        EXPECT_EQ(response.status, 400) << target;
        EXPECT_TRUE(body_of(response).contains("error")) << target;
    }
}

TEST_F(ApiRouterTest, FluentsAtAStepAndWhichStepsAreReachable) {
    board_.publish(snapshot(1, {{"f", "1"}}, 3));
    board_.publish(snapshot(2, {{"f", "2"}}, 5));
    board_.publish(snapshot(3, {{"f", "3"}}, 8));
    board_.publish(snapshot(4, {{"f", "4"}}, 11));  // the board keeps 3
    json at = body_of(get("/api/fluents?at=3"));
    EXPECT_EQ(at["at"], 3);
    EXPECT_EQ(at["seq"], 8);
    EXPECT_EQ(at["fluents"]["f"], "3");
    const HttpResponse gone = get("/api/fluents?at=1");
    EXPECT_EQ(gone.status, 404);
    EXPECT_EQ(body_of(gone)["reachable"]["from"], 2);
    EXPECT_EQ(body_of(gone)["reachable"]["to"], 4);
    const json list = body_of(get("/api/fluents"));
    EXPECT_EQ(list["current"], 4);
    EXPECT_EQ(list["capacity"], 3);
    ASSERT_EQ(list["steps"].size(), 3u);
    EXPECT_EQ(list["steps"][0], json({{"at", 2}, {"seq", 5}}));
}

TEST_F(ApiRouterTest, EventsGetThePortsReplyText) {
    HttpResponse ok = post("/api/exog", "on(3)\n");
    EXPECT_EQ(ok.status, 200);
    EXPECT_EQ(ok.body, "ok on(3)\n");
    EXPECT_EQ(ok.content_type, "text/plain; charset=utf-8");
    HttpResponse refused = post("/api/exog", "fly(me)");
    EXPECT_EQ(refused.status, 422);
    EXPECT_EQ(refused.body, "error not an exogenous action: fly(me)\n");
    HttpResponse two = post("/api/exog", "on(1)\non(2)\n");
    EXPECT_EQ(two.status, 400);
    EXPECT_EQ(two.body, "error one event per request\n");
    EXPECT_EQ(backend_.lines, (std::vector<std::string>{"on(3)", "fly(me)"}));
}

TEST_F(ApiRouterTest, ControlRequests) {
    for (const char* command : {"pause", "resume", "step", "halt"}) {
        const HttpResponse response = post("/api/control", std::string(command) + "\n");
        EXPECT_EQ(response.status, 200) << command;
        EXPECT_EQ(response.body, "ok " + std::string(command) + "\n");
    }
    const HttpResponse bad = post("/api/control", "explode");
    EXPECT_EQ(bad.status, 400);
    EXPECT_EQ(bad.body.rfind("error unknown control request", 0), 0u);
    EXPECT_EQ(backend_.commands, (std::vector<std::string>{"pause", "resume", "step", "halt"}));
}

TEST_F(ApiRouterTest, WrongMethodsAre405WithAllow) {
    struct Case { const char* method; const char* target; const char* allow; };
    for (const Case& c : {Case{"POST", "/api/state", "GET"}, Case{"GET", "/api/exog", "POST"},
                          Case{"GET", "/api/control", "POST"}, Case{"DELETE", "/", "GET"},
                          Case{"PUT", "/api/history", "GET"}, Case{"POST", "/api/stream", "GET"}}) {
        const HttpResponse response = router_.handle({c.method, c.target, "localhost:1", "", ""});
        EXPECT_EQ(response.status, 405) << c.method << " " << c.target;
        EXPECT_EQ(response.allow, c.allow) << c.target;
    }
    EXPECT_TRUE(backend_.commands.empty());
}

TEST_F(ApiRouterTest, UnknownPathsAre404) {
    for (const char* target : {"/api/nothing", "/api", "/nothing.html", "/../etc/passwd", "/api/state/x"})
        EXPECT_EQ(get(target).status, 404) << target;
}

TEST_F(ApiRouterTest, ThePageIsServed) {
    const HttpResponse page = get("/");
    EXPECT_EQ(page.status, 200);
    EXPECT_EQ(page.content_type, "text/html; charset=utf-8");
    EXPECT_NE(page.body.find("inspector.js"), std::string::npos);
    EXPECT_EQ(get("/index.html").body, page.body);
    const HttpResponse script = get("/inspector.js");
    EXPECT_EQ(script.content_type, "text/javascript; charset=utf-8");
    EXPECT_NE(script.body.find("/api/stream"), std::string::npos);
    EXPECT_EQ(get("/inspector.css").status, 200);
}

TEST_F(ApiRouterTest, OtherHostsAndOriginsAreRefused) {
    // DNS rebinding: the page of another site, its name now 127.0.0.1.
    HttpResponse response = router_.handle({"GET", "/api/state", "evil.example:8080", "", ""});
    EXPECT_EQ(response.status, 403);
    response = router_.handle({"GET", "/api/state", "", "", ""});
    EXPECT_EQ(response.status, 403);
    // A cross-site POST (a form or fetch from another origin).
    response = post("/api/control", "halt", "http://evil.example");
    EXPECT_EQ(response.status, 403);
    response = post("/api/exog", "on(1)", "null");
    EXPECT_EQ(response.status, 403);
    EXPECT_TRUE(backend_.commands.empty());
    EXPECT_TRUE(backend_.lines.empty());
    // Our own page's origin is fine.
    EXPECT_EQ(post("/api/exog", "on(1)", "http://127.0.0.1:8080").status, 200);
}

TEST(LoopbackHost, Names) {
    for (const char* host : {"127.0.0.1", "127.0.0.1:80", "localhost:9", "LOCALHOST", "127.1.2.3:5", "[::1]",
                             "[::1]:8080"})
        EXPECT_TRUE(loopback_host(host)) << host;
    for (const char* host : {"", "10.0.0.1", "128.0.0.1", "127.0.0.1.evil.com", "localhost.evil.com", "[::2]:1",
                             "127.0.0.256", "127.0.0", "localhost:", "localhost:x", "[::1]x", "evil.com:80"})
        EXPECT_FALSE(loopback_host(host)) << host;
}

TEST(QueryLong, Parameters) {
    long value = -1;
    bool bad = false;
    EXPECT_TRUE(query_long("a=1&from=42", "from", value, bad));
    EXPECT_FALSE(bad);
    EXPECT_EQ(value, 42);
    EXPECT_FALSE(query_long("fromage=3", "from", value, bad));
    EXPECT_TRUE(query_long("from=99999999999999999999", "from", value, bad));
    EXPECT_TRUE(bad);
}

}  // namespace
}  // namespace indigologd::inspector
