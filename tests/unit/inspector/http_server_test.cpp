// The inspector's HTTP server over real loopback sockets: answers, keep-alive,
// the limits (413 oversize body, 431 oversize header, 503 too many
// connections), malformed requests (400), loopback only, and the live
// stream of trace records.
#include "inspector/inspector.hpp"

#include <gtest/gtest.h>

#include <thread>

#include "fake_backend.hpp"
#include "http_client.hpp"

namespace indigologd::inspector {
namespace {

using json = nlohmann::json;
using test::HttpClient;

class HttpServerTest : public ::testing::Test {
protected:
    void start(HttpServerConfig config = {}) {
        inspector_ = std::make_unique<Inspector>(config, backend_, InspectorLimits{50, 10});
        inspector_->start();
    }
    void TearDown() override {
        if (inspector_) inspector_->stop();
    }
    void record(long seq, const std::string& kind, const std::string& term) {
        nlohmann::ordered_json line = {{"seq", seq}, {"time", "2026-12-21T10:00:00.000Z"}, {"kind", kind}, {"term", term}};
        inspector_->on_trace_record(seq, kind, line.dump());
    }
    unsigned short port() const { return inspector_->port(); }

    test::FakeBackend backend_;
    std::unique_ptr<Inspector> inspector_;
};

TEST_F(HttpServerTest, StateOverTheWireWithKeepAlive) {
    start();
    ASSERT_NE(port(), 0);
    HttpClient client(port());
    ASSERT_TRUE(client.connected());
    for (int i = 0; i < 3; ++i) {  // one connection, several requests
        auto reply = client.request("GET", "/api/state");
        ASSERT_TRUE(reply) << i;
        EXPECT_EQ(reply->status, 200);
        EXPECT_EQ(reply->headers["content-type"], "application/json");
        EXPECT_EQ(reply->headers["cache-control"], "no-store");
        const json state = json::parse(reply->body);
        EXPECT_EQ(state["status"], "starting");
    }
    auto event = client.request("POST", "/api/exog", "on(2)");
    ASSERT_TRUE(event);
    EXPECT_EQ(event->status, 200);
    EXPECT_EQ(event->body, "ok on(2)\n");
}

TEST_F(HttpServerTest, MethodNotAllowedCarriesAllow) {
    start();
    HttpClient client(port());
    auto reply = client.request("GET", "/api/control");
    ASSERT_TRUE(reply);
    EXPECT_EQ(reply->status, 405);
    EXPECT_EQ(reply->headers["allow"], "POST");
    reply = client.request("GET", "/no/such/page");
    ASSERT_TRUE(reply);
    EXPECT_EQ(reply->status, 404);
}

TEST_F(HttpServerTest, OversizeBodyIs413AndNothingIsHandedOn) {
    HttpServerConfig config;
    config.max_body_bytes = 1024;
    start(config);
    HttpClient client(port());
    // Only the header: the length alone is refused, the body need not come.
    ASSERT_TRUE(client.send_raw("POST /api/exog HTTP/1.1\r\nHost: 127.0.0.1\r\nContent-Length: 5000000\r\n\r\n" +
                                std::string(2000, 'a')));
    auto reply = client.read_reply();
    ASSERT_TRUE(reply);
    EXPECT_EQ(reply->status, 413);
    EXPECT_NE(reply->body.find("larger than 1024"), std::string::npos);
    EXPECT_TRUE(backend_.lines.empty());
    // A chunked body that grows past the limit too.
    HttpClient chunked(port());
    std::string body;
    for (int i = 0; i < 4; ++i) body += "200\r\n" + std::string(512, 'b') + "\r\n";
    ASSERT_TRUE(chunked.send_raw("POST /api/exog HTTP/1.1\r\nHost: 127.0.0.1\r\nTransfer-Encoding: chunked\r\n\r\n" + body));
    reply = chunked.read_reply();
    ASSERT_TRUE(reply);
    EXPECT_EQ(reply->status, 413);
    EXPECT_TRUE(backend_.lines.empty());
    // The server goes on.
    HttpClient after(port());
    EXPECT_EQ(after.request("GET", "/api/state")->status, 200);
}

TEST_F(HttpServerTest, OversizeHeaderIs431) {
    HttpServerConfig config;
    config.max_header_bytes = 2048;
    start(config);
    HttpClient client(port());
    auto reply = client.request("GET", "/api/state", "", "X-Filler: " + std::string(4096, 'x') + "\r\n");
    ASSERT_TRUE(reply);
    EXPECT_EQ(reply->status, 431);
}

TEST_F(HttpServerTest, MalformedRequestsAre400AndClosed) {
    start();
    for (const std::string& garbage : {std::string("HELLO\r\n\r\n"),
                                      std::string("GET / HTTP/1.1\r\nContent-Length: x\r\n\r\n"),
                                      std::string("\x01\x02\x03\r\n\r\n")}) {
        HttpClient client(port());
        ASSERT_TRUE(client.send_raw(garbage));
        auto reply = client.read_reply();
        ASSERT_TRUE(reply) << garbage;
        EXPECT_EQ(reply->status, 400) << garbage;
        EXPECT_TRUE(client.closed_by_server()) << garbage;
    }
    EXPECT_EQ(HttpClient(port()).request("GET", "/api/state")->status, 200);
}

TEST_F(HttpServerTest, ForeignHostHeaderIs403) {
    start();
    HttpClient client(port());
    auto reply = client.request("GET", "/api/state", "", "", "rebound.example:" + std::to_string(port()));
    ASSERT_TRUE(reply);
    EXPECT_EQ(reply->status, 403);
    reply = client.request("POST", "/api/control", "halt", "Origin: http://elsewhere.example\r\n");
    ASSERT_TRUE(reply);
    EXPECT_EQ(reply->status, 403);
    EXPECT_TRUE(backend_.commands.empty());
}

TEST_F(HttpServerTest, TooManyConnectionsAre503) {
    HttpServerConfig config;
    config.max_connections = 2;
    start(config);
    HttpClient first(port()), second(port());
    ASSERT_TRUE(first.request("GET", "/api/state"));  // both are being served
    ASSERT_TRUE(second.request("GET", "/api/state"));
    HttpClient third(port());
    ASSERT_TRUE(third.send_raw("GET /api/state HTTP/1.1\r\nHost: 127.0.0.1\r\n\r\n"));
    auto reply = third.read_reply();
    ASSERT_TRUE(reply);
    EXPECT_EQ(reply->status, 503);
}

TEST_F(HttpServerTest, OnlyLoopbackAddresses) {
    for (const char* address : {"0.0.0.0", "::", "192.0.2.1"}) {
        HttpServerConfig config;
        config.address = address;
        Inspector inspector(config, backend_);
        EXPECT_THROW(inspector.start(), std::runtime_error) << address;
    }
    HttpServerConfig config;
    config.address = "127.0.0.1";
    Inspector inspector(config, backend_);
    EXPECT_NO_THROW(inspector.start());
    EXPECT_NE(inspector.port(), 0);
}

TEST_F(HttpServerTest, HistoryAndTheLiveStream) {
    start();
    record(1, "start", "start");
    record(2, "action", "up");
    HttpClient history(port());
    auto reply = history.request("GET", "/api/history?from=2");
    ASSERT_TRUE(reply);
    const json page = json::parse(reply->body);
    ASSERT_EQ(page["records"].size(), 1u);
    EXPECT_EQ(page["records"][0]["term"], "up");

    HttpClient stream(port());
    ASSERT_TRUE(stream.send_raw("GET /api/stream?from=2 HTTP/1.1\r\nHost: 127.0.0.1\r\n\r\n"));
    auto head = stream.read_reply();
    ASSERT_TRUE(head);
    EXPECT_EQ(head->status, 200);
    EXPECT_EQ(head->headers["content-type"], "text/event-stream");
    // What was there from seq 2, then what comes.
    std::string text = stream.read_until("id: 2\n");
    EXPECT_NE(text.find("data: {\"seq\":2,"), std::string::npos) << text;
    record(3, "exog", "on(3)");
    record(4, "device", "elevator");
    text = stream.read_until("id: 4\n");
    EXPECT_NE(text.find("id: 3\ndata: {\"seq\":3,\"time\":\"2026-12-21T10:00:00.000Z\",\"kind\":\"exog\",\"term\":\"on(3)\"}\n\n"),
              std::string::npos)
        << text;
}

TEST_F(HttpServerTest, AStreamThatFellBehindIsToldTheGap) {
    start();
    for (long seq = 1; seq <= 120; ++seq) record(seq, "action", "a");  // the ring keeps 50
    HttpClient stream(port());
    ASSERT_TRUE(stream.send_raw("GET /api/stream?from=1 HTTP/1.1\r\nHost: 127.0.0.1\r\n\r\n"));
    const std::string text = stream.read_until("id: 120\n");
    EXPECT_NE(text.find("event: gap\ndata: {\"from\":1,\"to\":70}"), std::string::npos) << text.substr(0, 400);
    EXPECT_EQ(text.find("id: 70\n"), std::string::npos);
    EXPECT_NE(text.find("id: 71\n"), std::string::npos);
}

TEST_F(HttpServerTest, StopClosesStreams) {
    start();
    HttpClient stream(port());
    ASSERT_TRUE(stream.send_raw("GET /api/stream HTTP/1.1\r\nHost: 127.0.0.1\r\n\r\n"));
    ASSERT_TRUE(stream.read_reply());
    inspector_->stop();
    EXPECT_TRUE(stream.closed_by_server());
}

}  // namespace
}  // namespace indigologd::inspector
