#pragma once
// One connection to the inspector: reads requests (keep-alive) with the
// limits of HttpServerConfig, answers each with what the ApiRouter says,
// and for /api/stream turns into a Server-Sent Events stream of the trace
// records from the RecordRing (`id: SEQ`, `data: RECORD`).
#include <boost/asio.hpp>
#include <boost/beast/core.hpp>
#include <boost/beast/http.hpp>

#include <functional>
#include <memory>
#include <optional>
#include <string>

#include "inspector/api_router.hpp"
#include "inspector/http_server_config.hpp"
#include "inspector/record_ring.hpp"

namespace indigologd::inspector {

class HttpServer;

class HttpSession : public std::enable_shared_from_this<HttpSession> {
public:
    using Closed = std::function<void(HttpSession*)>;
    HttpSession(boost::asio::ip::tcp::socket socket, HttpServer& server, ApiRouter& router, RecordRing& ring,
                Closed closed);
    ~HttpSession();

    void start();
    // Answers 503 and closes (too many connections).
    void refuse(const std::string& message);
    // Server thread: new records may be in the ring.
    void wake();
    void close();

private:
    using Response = boost::beast::http::response<boost::beast::http::string_body>;
    void read_next();
    void on_read(const boost::system::error_code& error);
    void answer(const HttpResponse& reply, bool keep_alive);
    void send(std::shared_ptr<Response> response);
    void finish_then_drain();
    void drain();
    void start_stream(long from);
    void pump();
    void watch_peer();
    void heartbeat();

    boost::beast::tcp_stream stream_;
    HttpServer& server_;
    ApiRouter& router_;
    RecordRing& ring_;
    const HttpServerConfig& config_;
    Closed closed_;
    boost::beast::flat_buffer buffer_;
    std::optional<boost::beast::http::request_parser<boost::beast::http::string_body>> parser_;
    std::shared_ptr<Response> response_;
    bool close_after_write_ = false;
    // Live stream
    bool streaming_ = false;
    bool writing_ = false;
    long next_seq_ = 1;
    std::shared_ptr<std::string> out_;
    boost::asio::steady_timer heartbeat_timer_;
    char scratch_[4096];
};

}  // namespace indigologd::inspector
